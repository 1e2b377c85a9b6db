"""The scripts that guard docs/ and make bench: scripts/bench_guard.py and scripts/tables.py."""
import glob
import json
import os
import re
import subprocess
import sys

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GUARD = os.path.join(SOURCE, "scripts", "bench_guard.py")


def bench_result(train_s, peer_train_s, offline_s=7.0, peer_offline_s=7.0):
    return {"threads": 1, "config": "paper", "train_step_s": train_s, "offline": {"5": {"s": offline_s}},
            "stream": {"none": {"frame10_ms": 5.0}},
            "peer": {"train_b32_T60_step_s": peer_train_s, "offline_b64_T60_5steps_s": peer_offline_s,
                     "stream_naive_ms_frame10": 10.0}}


def guard(tmp_path, result, *flags):
    path = tmp_path / "result.json"
    path.write_text(json.dumps(result))
    return subprocess.run([sys.executable, GUARD, str(path), "--record", str(tmp_path / "record.json"), *flags],
                          capture_output=True, text=True)


def test_the_guard_fails_on_a_ratio_worse_than_its_record_by_more_than_ten_percent(tmp_path):
    first = guard(tmp_path, bench_result(2.0, 1.0), "--update")  # the record: training 2.0, offline 1.0
    assert first.returncode == 0, first.stdout + first.stderr
    assert json.loads((tmp_path / "record.json").read_text())["threads 1"]["ratios"]["training step 32x60"] == 2.0
    same = guard(tmp_path, bench_result(2.1, 1.0))  # 5 % worse: within the tolerance
    assert same.returncode == 0, same.stdout
    assert "+5.0 %" in same.stdout
    worse = guard(tmp_path, bench_result(2.4, 1.0))  # 20 % worse
    assert worse.returncode == 1
    assert "WORSE" in worse.stdout and "training step 32x60" in worse.stdout.splitlines()[-1]
    # A slower machine slows both sides: the ratio, and so the verdict, stays.
    slower = guard(tmp_path, bench_result(4.0, 2.0, 14.0, 14.0))
    assert slower.returncode == 0, slower.stdout
    better = guard(tmp_path, bench_result(1.0, 1.0))
    assert better.returncode == 0 and "-50.0 %" in better.stdout


def test_the_guard_has_nothing_to_compare_without_the_peer(tmp_path):
    result = bench_result(2.0, 1.0)
    del result["peer"]
    out = guard(tmp_path, result)
    assert out.returncode == 0 and "no peer" in out.stdout


def test_the_committed_record_reads(tmp_path):
    out = subprocess.run([sys.executable, GUARD, str(tmp_path / "missing.json")], capture_output=True, text=True)
    assert out.returncode != 0  # a missing result is an error, not a pass
    record = json.load(open(os.path.join(SOURCE, "bench", "records", "peer_ratios.json")))
    assert record["threads 1"]["ratios"]["training step 32x60"] > 0


def test_a_stale_table_is_found(tmp_path):
    """tables.py --check passes on this checkout, and fails where a marked table differs from its data."""
    tables = os.path.join(SOURCE, "scripts", "tables.py")
    here = subprocess.run([sys.executable, tables, "--check"], capture_output=True, text=True)
    assert here.returncode == 0, here.stderr
    (tmp_path / "docs" / "data").mkdir(parents=True)
    (tmp_path / "docs" / "data" / "heldout_reads.tsv").write_text("date\tset\tmodel\twhat\n2026-12-25\theld\tm\tx\n")
    shown = subprocess.run([sys.executable, tables, "--root", str(tmp_path), "--show", "heldout-reads"],
                           capture_output=True, text=True)
    assert shown.returncode == 0 and shown.stdout.startswith("| date | set | model | what |"), shown.stderr
    doc = tmp_path / "docs" / "x.md"
    doc.write_text("text\n<!-- table: heldout-reads -->\n" + shown.stdout + "<!-- /table -->\n")
    check = [sys.executable, tables, "--root", str(tmp_path), "--check"]
    assert subprocess.run(check, capture_output=True).returncode == 0
    doc.write_text(doc.read_text().replace("2026-12-25", "2026-12-24"))  # a stale label
    stale = subprocess.run(check, capture_output=True, text=True)
    assert stale.returncode == 1 and "docs/x.md: table 'heldout-reads'" in stale.stderr
    assert subprocess.run([sys.executable, tables, "--root", str(tmp_path), "--write"]).returncode == 0
    assert subprocess.run(check, capture_output=True).returncode == 0 and "2026-12-25" in doc.read_text()


# Where the library may write to stdout or stderr itself (issue #54, item 3): the default log sink,
# the progress bar and the server's access log. Everything else goes through log.h.
PRINTING_ALLOWED = {"src/common/log.cpp", "src/common/progress.cpp", "src/serve/server.cpp"}
PRINTS = re.compile(r"std::(cerr|cout|clog)\s*<<|(?<![sn])printf\s*\(|\bfprintf\s*\(|\bf?puts\s*\(|\bputchar\s*\(")


def test_the_library_does_not_print():
    found = []
    for folder, _, files in os.walk(os.path.join(SOURCE, "src")):
        for name in files:
            path = os.path.join(folder, name)
            relative = os.path.relpath(path, SOURCE)
            if not name.endswith((".cpp", ".h")) or relative in PRINTING_ALLOWED:
                continue
            with open(path, encoding="utf-8") as f:
                found += [f"{relative}:{n}: {line.strip()}" for n, line in enumerate(f, 1) if PRINTS.search(line)]
    assert not found, "the library prints (use log_info / log_warning, arflow/log.h):\n" + "\n".join(found)


FLAG_LITERAL = re.compile(r'"[^"]*(?<![\w-])--[a-z][a-z0-9-]*')


def code_of(line):
    """A C++ line without its // comment (a // inside a string literal stays)."""
    for match in re.finditer("//", line):
        if line[:match.start()].count('"') % 2 == 0:
            return line[:match.start()]
    return line


def test_the_library_names_no_flags():
    """The library's messages name its fields (UserError::field, "max_sessions"); the command line
    maps fields to flags (tools/arflow/flags.h), the Python module to keyword arguments."""
    found = []
    for folder, _, files in os.walk(os.path.join(SOURCE, "src")):
        for name in files:
            if not name.endswith((".cpp", ".h")):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                found += [f"{os.path.relpath(path, SOURCE)}:{n}: {line.strip()}" for n, line in enumerate(f, 1)
                          if FLAG_LITERAL.search(code_of(line))]
    assert not found, "the library names a command-line flag (name the field: fail_field):\n" + "\n".join(found)


def test_the_flag_check_sees_a_flag():
    assert FLAG_LITERAL.search(code_of('  fail("x", "use --resume");'))
    assert not FLAG_LITERAL.search(code_of('  fail("x", "y");  // the CLI says "use --resume"'))
    assert not FLAG_LITERAL.search(code_of('  fail_field("resume", "no checkpoint: " + path);'))
    assert FLAG_LITERAL.search(code_of('  return "http://" + host + " (--allow-host)";'))


LAYER_CALL = re.compile(r'arflow_layer\((\w+) "([^"]*)"')
INCLUDE = re.compile(r'#include\s+"([^"]+)"')


def declared_layers(cmake_text):
    """{layer: the layers its arflow_layer(...) call names} from CMakeLists.txt's text."""
    return {m.group(1): set(filter(None, m.group(2).split(";"))) for m in LAYER_CALL.finditer(cmake_text)}


def included_layers(source):
    """{layer: the other layers whose headers (public arflow/x.h or internal x.h) its sources and
    public headers include} from the tree under `source`."""
    layers = sorted(os.listdir(os.path.join(source, "src")))
    owner = {"arflow/version.h": "common"}  # generated into the build folder, common's include path
    for layer in layers:
        for header in glob.glob(os.path.join(source, "include", layer, "arflow", "*.h")):
            owner["arflow/" + os.path.basename(header)] = layer
        for header in glob.glob(os.path.join(source, "src", layer, "*.h")):
            owner[os.path.basename(header)] = layer
    uses = {}
    for layer in layers:
        files = glob.glob(os.path.join(source, "src", layer, "*")) + glob.glob(os.path.join(source, "include", layer,
                                                                                           "arflow", "*.h"))
        found = set()
        for path in files:
            with open(path, encoding="utf-8") as f:
                found |= {owner.get(m.group(1)) for m in INCLUDE.finditer(f.read())}
        uses[layer] = found - {None, layer}
    return uses


def documented_layers(markdown):
    """{layer: the layers of its "uses" cell} from docs/architecture.md's table of layers."""
    table = markdown[markdown.index("| layer (bottom to top) | uses |"):].split("\n\n")[0]
    rows = re.findall(r"^\| `(\w+)` \| ([^|]*) \|", table, re.M)
    return {layer: set(re.findall(r"\b[a-z]+\b", cell)) for layer, cell in rows}


def test_each_layer_declares_the_layers_it_includes():
    with open(os.path.join(SOURCE, "CMakeLists.txt")) as f:
        declared = declared_layers(f.read())
    included = included_layers(SOURCE)
    assert set(declared) == set(included), (sorted(declared), sorted(included))
    wrong = {layer: {"undeclared": sorted(included[layer] - uses), "unused": sorted(uses - included[layer])}
             for layer, uses in declared.items() if uses != included[layer]}
    assert not wrong, f"CMakeLists.txt's arflow_layer lists differ from what each layer includes: {wrong}"
    with open(os.path.join(SOURCE, "docs", "architecture.md"), encoding="utf-8") as f:
        documented = documented_layers(f.read())
    differ = {layer: sorted(documented.get(layer, set()) & set(declared)) for layer in declared
              if documented.get(layer, set()) & set(declared) != declared[layer]}
    assert not differ, f"docs/architecture.md's uses column differs from CMakeLists.txt: {differ}"


def test_the_layer_check_sees_an_undeclared_and_an_unused_layer():
    declared = declared_layers('arflow_layer(flow "common;model" a.cpp)\narflow_layer(common "" b.cpp)')
    assert declared == {"flow": {"common", "model"}, "common": set()}
    included = included_layers(SOURCE)
    assert included["flow"] != {"common", "model"}  # flow includes physics and run too: the test above would fail
    table = "| layer (bottom to top) | uses | owns |\n|---|---|---|\n| `flow` | common, model | the flow |\n"
    assert documented_layers(table) == {"flow": {"common", "model"}}


def test_the_print_check_sees_a_print():
    assert PRINTS.search('  std::cerr << "x";') and PRINTS.search('std::printf("%d", 1);')
    assert PRINTS.search('fprintf(stderr, "x")') and not PRINTS.search('std::snprintf(buf, 8, "%d", 1);')
