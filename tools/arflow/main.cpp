// arflow: action -> reaction motion synthesis (ARFlow). See README.md and `arflow --help`.
#include <iostream>

#include <torch/torch.h>
#include <torch/version.h>

#include "arflow/errors.h"
#include "arflow/version.h"
#include "allocator.h"
#include "commands.h"
#include "flags.h"

int main(int argc, char** argv) {
  CLI::App app{
      "arflow: human action->reaction motion synthesis with flow matching (ARFlow).\n"
      "Motion files are ReGenNet-layout .npy pairs [T,56,6] (see README.md)."};
  app.name("arflow");
  app.set_version_flag("--version", std::string("arflow ") + ARFLOW_VERSION + " (LibTorch " + TORCH_VERSION + ")");
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows every default
  app.fallthrough();
  int threads = 0;
  app.add_option("--threads", threads,
                 "intra-op threads for LibTorch and OpenBLAS (0 = their defaults, the number of cores)")
      ->check(CLI::NonNegativeNumber);

  arflow::cli::command_line().assign(argv, argv + argc);
  arflow::cli::Commands commands;
  arflow::cli::register_motion_commands(app, commands);
  arflow::cli::register_data_commands(app, commands);
  arflow::cli::register_model_commands(app, commands);
  arflow::cli::register_stream_commands(app, commands);
  arflow::cli::register_bench_commands(app, commands);
  arflow::cli::register_eval_commands(app, commands);
  arflow::cli::register_serve_commands(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "arflow: error: " << e.what() << " (see arflow --help)\n";
    return 2;
  }

  arflow::install_interrupt_handler();
  arflow::use_steady_allocator();
  try {
    if (threads > 0) arflow::set_compute_threads(threads);
    for (auto& command : commands)
      if (command.app->parsed()) command.run();
    return 0;
  } catch (const arflow::UserError& e) {
    std::cerr << "arflow: error: " << arflow::cli::cli_message(e) << "\n";
    return 2;
  } catch (const arflow::ExitWith& e) {
    if (*e.what()) std::cerr << "arflow: error: " << e.what() << "\n";
    return e.code();
  } catch (const arflow::Interrupted&) {
    std::cerr << "arflow: interrupted (no partial output file was left)\n";
    return 130;
  } catch (const c10::Error& e) {
    std::cerr << "arflow: internal error: " << e.what_without_backtrace() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "arflow: internal error: " << e.what() << "\n";
    return 1;
  }
}
