#pragma once
// The CLI's subcommands. Each register_* adds subcommands to the app and the function that runs
// each one after parsing. The CLI is thin: it parses flags and calls the library.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace arflow::cli {

struct Command {
  CLI::App* app;
  std::function<void()> run;
};
using Commands = std::vector<Command>;

void register_motion_commands(CLI::App& app, Commands& commands);  // info, fk, export
void register_data_commands(CLI::App& app, Commands& commands);    // synth, data
void register_model_commands(CLI::App& app, Commands& commands);   // train, sample
void register_stream_commands(CLI::App& app, Commands& commands);  // stream
void register_bench_commands(CLI::App& app, Commands& commands);   // bench
void register_eval_commands(CLI::App& app, Commands& commands);    // recognizer, eval
void register_serve_commands(CLI::App& app, Commands& commands);   // serve

}  // namespace arflow::cli
