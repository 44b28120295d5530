"""The command line's output and message rules (issue 9, items 5 to 8), on the real console script.

- Output that cannot be written is an error: exit 1, one line on stderr (a closed stdout,
  a full disk), never a traceback and never a silent exit 0.
- A broken pipe ends quietly with exit 141 (128 + SIGPIPE, what the shell reports for cat or
  grep there) in every output mode; Ctrl-C quietly with 130; the file being written is removed.
- A closed or failing stderr is not an error: a successful run still exits 0.
- Unparsable text is a usage error (2), a number outside its limits bad input (1), one line
  naming the option, the same in every command.
- What is echoed from input has its control characters escaped.
"""

from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import time

import pytest
from test_cli import assert_one_line_error

ESC = "\x1b"


def run_redirected(helicalc_exe, cli_env, args, redirect, cwd=None):
    """The console script with a shell redirection (">&-": stdout closed, "2>/dev/full": a
    stderr that fails), the streams not redirected piped."""
    return subprocess.run(["sh", "-c", f'exec "$0" "$@" {redirect}', helicalc_exe, *map(str, args)],
                          cwd=cwd, env=cli_env, capture_output=True, text=True, timeout=60, check=False)


def run_closed(helicalc_exe, cli_env, args, close="stdout", cwd=None):
    """The console script with stdout (">&-") or stderr ("2>&-") closed, the other piped."""
    return run_redirected(helicalc_exe, cli_env, args, ">&-" if close == "stdout" else "2>&-", cwd)


def run_into_broken_pipe(helicalc_exe, cli_env, args, cwd=None):
    """The console script writing into a pipe whose reader has already gone: every write to
    stdout fails with EPIPE (deterministic, unlike `| head -1`, which may read it all)."""
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        return subprocess.run([helicalc_exe, *map(str, args)], cwd=cwd, env=cli_env, stdout=write_end,
                              stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True, timeout=60, check=False)
    finally:
        os.close(write_end)


def one_line(proc, code, *fragments):
    """The exit code, and stderr exactly one line holding the fragments (test_cli's check)."""
    assert proc.returncode == code, (proc.returncode, proc.stderr)
    return assert_one_line_error(proc, *fragments)


# ----------------------------------------------------------------------------- item 5 and 6: a closed stdout

STDOUT_COMMANDS = {
    "hover-table": ["hover"],
    "hover-json": ["hover", "--json"],
    "sweep-csv": ["sweep", "--vz", "0:1", "--csv", "-"],
    "sweep-table": ["sweep", "--vz", "0:1"],
    "configs": ["configs"],
    "polar-show": ["polar", "show", "naca0012", "--alpha", "0:4:2"],
    "momentum": ["momentum", "--weight-kg", "1000"],
    "version": ["--version"],
}


@pytest.mark.parametrize("args", STDOUT_COMMANDS.values(), ids=STDOUT_COMMANDS.keys())
def test_a_closed_stdout_is_an_error(helicalc_exe, cli_env, args):
    """`helicalc hover >&-` exited 0 having written nothing; `--json >&-` and `--csv - >&-`
    ended in an AttributeError traceback."""
    one_line(run_closed(helicalc_exe, cli_env, args), 1, "error: stdout: cannot write output: stdout is closed")


def test_a_closed_stdout_is_fine_when_nothing_goes_there(helicalc_exe, cli_env, tmp_path):
    proc = run_closed(helicalc_exe, cli_env, ["polar", "convert", "naca0012", "n.csv"], cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "n.csv").is_file() and "wrote n.csv" in proc.stderr


@pytest.mark.parametrize("args, redirect", [
    (["hover"], ">/dev/full"), (["sweep", "--vz", "0:1", "--json"], ">/dev/full"),
    (["sweep", "--vz", "0:1", "--csv", "-"], ">/dev/full"), (["sweep", "--vz", "0:1", "--csv", "/dev/full"], ""),
], ids=["table", "json", "csv", "csv-file"])
def test_a_full_disk_is_an_error(helicalc_exe, cli_env, args, redirect):
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    one_line(run_redirected(helicalc_exe, cli_env, args, redirect), 1, "cannot write output: No space left on device")


# ----------------------------------------------------------------------------- item 6: a closed stderr

@pytest.mark.parametrize("args", [["hover"], ["sweep", "--vz", "0:2", "--csv", "-"], ["hover", "--rpm", "600"]],
                         ids=["hover", "sweep-csv", "with-warnings"])
def test_a_closed_stderr_is_not_an_error(helicalc_exe, cli_env, args):
    proc = run_closed(helicalc_exe, cli_env, args, close="stderr")
    assert proc.returncode == 0 and proc.stdout.strip(), proc
    assert proc.stderr == ""


def test_a_closed_stderr_keeps_the_exit_code_of_bad_input(helicalc_exe, cli_env):
    assert run_closed(helicalc_exe, cli_env, ["hover", "--collective", "99"], close="stderr").returncode == 1
    assert run_closed(helicalc_exe, cli_env, ["hover", "--collective", "abc"], close="stderr").returncode == 2


def test_a_failing_stderr_is_not_an_error(helicalc_exe, cli_env):
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    for args, code in ((["hover", "--rpm", "600"], 0), (["hover", "--collective", "99"], 1)):
        proc = run_redirected(helicalc_exe, cli_env, args, "2>/dev/full")
        assert proc.returncode == code, proc
        assert (code == 0) == bool(proc.stdout.strip())


# ----------------------------------------------------------------------------- item 6: a broken pipe

BROKEN_PIPE = {
    "sweep-table": ["sweep", "--vz", "0:20"],
    "sweep-json": ["sweep", "--vz", "0:20", "--json"],
    "sweep-csv": ["sweep", "--vz", "0:20", "--csv", "-"],
    "sweep-csv-dev-stdout": ["sweep", "--vz", "0:20", "--csv", "/dev/stdout"],
    "hover-table": ["hover"],
    "hover-json": ["hover", "--json"],
    "hover-csv": ["hover", "--csv", "-"],
    "polar-list": ["polar", "list"],
    "trim": ["trim", "--weight-kg", "1000"],
    "version": ["--version"],
}


@pytest.mark.parametrize("args", BROKEN_PIPE.values(), ids=BROKEN_PIPE.keys())
def test_a_broken_pipe_ends_quietly_with_141_in_every_mode(helicalc_exe, cli_env, args):
    """A table gave 1 and a message, JSON and CSV 0 (or 1); now every mode ends the same way."""
    proc = run_into_broken_pipe(helicalc_exe, cli_env, args)
    assert proc.returncode == 141, (proc.returncode, proc.stderr)
    assert proc.stderr == ""


@pytest.mark.parametrize("mode", [[], ["--json"], ["--csv", "-"]], ids=["table", "json", "csv"])
def test_sweep_into_head(helicalc_exe, cli_env, tmp_path, mode):
    """The issue's reproduction, `helicalc sweep --vz 0:100 --csv - | head -1` (large enough
    here that the pipe surely breaks): the same status in every mode, nothing on stderr."""
    command = (f'"{helicalc_exe}" sweep caradonna_tung --stations 20 --vz 0:100:0.1 {" ".join(mode)} '
               '2>err.txt | head -1 >/dev/null; echo "${PIPESTATUS[0]}"; cat err.txt')
    proc = subprocess.run(["bash", "-c", command], env=cli_env, capture_output=True, text=True, timeout=120,
                          cwd=tmp_path, check=False)
    status, *err = proc.stdout.splitlines()
    assert status == "141", proc.stdout
    assert [line for line in err if not line.startswith("warning: ")] == [], proc.stdout  # nothing about the pipe


def test_a_broken_pipe_leaves_no_file(helicalc_exe, cli_env, tmp_path):
    """JSON to a broken stdout while the CSV streams to a file: the file is abandoned whole."""
    proc = run_into_broken_pipe(helicalc_exe, cli_env, ["sweep", "--vz", "0:20", "--json", "--csv", "out.csv"],
                                cwd=tmp_path)
    assert proc.returncode == 141 and proc.stderr == ""
    assert list(tmp_path.iterdir()) == []


# ----------------------------------------------------------------------------- item 8: interrupts and stale files

def _start_long_sweep(helicalc_exe, cli_env, folder):
    """A streamed sweep that takes several seconds alone (200,001 points), so that the signal a
    test sends after its temporary file appears lands while it runs, even on a loaded machine
    (50,001 points could finish first there); the signal ends it at once."""
    proc = subprocess.Popen([helicalc_exe, "sweep", "caradonna_tung", "--stations", "20", "--vz", "0:10:0.00005",
                             "--csv", "out.csv"], cwd=folder, env=cli_env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    deadline = time.monotonic() + 30
    while not any(p.name.endswith(".tmp") for p in folder.iterdir()):
        assert proc.poll() is None, "the sweep ended before its temporary file appeared"
        assert time.monotonic() < deadline, "no temporary file appeared"
        time.sleep(0.02)
    return proc


def test_ctrl_c_while_writing_leaves_no_temporary_file(helicalc_exe, cli_env, tmp_path):
    proc = _start_long_sweep(helicalc_exe, cli_env, tmp_path)
    try:
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert err == b""  # quietly: no traceback, no "Aborted!"
    assert list(tmp_path.iterdir()) == []


def test_a_stale_temporary_file_is_harmless(helicalc_exe, cli_env, tmp_path, run_helicalc):
    """What SIGKILL leaves (no handler can run): a hidden .out.csv.XXXXXXXX.tmp, readable by
    its owner only; helicalc never reads it, and the next run writes out.csv beside it."""
    proc = _start_long_sweep(helicalc_exe, cli_env, tmp_path)
    proc.kill()
    proc.communicate(timeout=30)
    (stale,) = [p for p in tmp_path.iterdir()]
    assert stale.name.startswith(".out.csv.") and stale.name.endswith(".tmp")
    assert stat.S_IMODE(stale.stat().st_mode) == 0o600
    before = stale.read_bytes()
    again = run_helicalc("sweep", "caradonna_tung", "--stations", "20", "--vz", "0:2", "--csv", "out.csv",
                         cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    assert (tmp_path / "out.csv").read_text().count("\n") == 4
    assert stale.read_bytes() == before  # neither read, reused nor removed


# ----------------------------------------------------------------------------- item 7: one rule for option values

# (command line, exit code, the message): the same mistake, the same code and words everywhere
SAME_MISTAKE = {
    "weight zero": (1, "error: command line: --weight-kg: must be > 0.0 (got 0.0)", [
        ["trim", "--weight-kg", "0"], ["momentum", "--weight-kg", "0"], ["bet", "--weight-kg", "0"],
        ["states", "--weight-kg", "0"], ["check", "--weight-kg", "0"], ["ceiling", "--weight-kg", "0"]]),
    "weight nan": (1, "error: command line: --weight-kg: must be a finite number (got nan)", [
        ["trim", "--weight-kg", "nan"], ["momentum", "--weight-kg", "nan"], ["bet", "--weight-kg", "nan"],
        ["states", "--weight-kg", "nan"], ["check", "--weight-kg", "nan"], ["ceiling", "--weight-kg", "nan"]]),
    "collective nan": (1, "error: command line: --collective: must be a finite number (got nan)", [
        ["hover", "--collective", "nan"], ["climb", "--collective", "nan"], ["sweep", "--collective", "nan"],
        ["autorotation", "--collective", "nan"], ["bet", "--collective", "nan"], ["check", "--collective", "nan"],
        ["states", "--collective", "nan"]]),
    "collective beyond its limit": (1, "error: command line: --collective: must be <= 45.0 (got 99.0)", [
        ["hover", "--collective", "99"], ["sweep", "--collective", "99"], ["autorotation", "--collective", "99"],
        ["bet", "--collective", "99"]]),
    "climb rate inf": (1, "error: command line: --vz: must be a finite number (got inf)", [
        ["climb", "--vz", "inf"], ["sweep", "--vz", "0:inf"], ["trim", "--weight-kg", "1000", "--vz", "inf"],
        ["momentum", "--weight-kg", "1000", "--vz", "inf"], ["ceiling", "--weight-kg", "1000", "--vz", "inf"]]),
    "climb rate beyond its limit": (1, "error: command line: --vz: must be <= 200.0 (got 1e+300)", [
        ["climb", "--vz", "1e300"], ["sweep", "--vz", "1e300"], ["trim", "--weight-kg", "1000", "--vz", "1e300"],
        ["momentum", "--weight-kg", "1000", "--vz", "1e300"]]),
    "reynolds zero": (1, "error: command line: --reynolds: must be > 0.0 (got 0.0)", [
        ["polar", "show", "naca0015", "--reynolds", "0"], ["polar", "convert", "naca0015", "x.csv", "--reynolds", "0"]]),
}
UNPARSABLE = {  # text that is not a number or a range: a usage error, wherever it is given
    "collective abc": ["hover --collective abc", "climb --collective abc", "sweep --collective abc",
                       "autorotation --collective abc", "bet --collective abc", "check --collective abc"],
    "weight abc": ["trim --weight-kg abc", "momentum --weight-kg abc", "bet --weight-kg abc",
                   "states --weight-kg abc", "check --weight-kg abc", "ceiling --weight-kg abc"],
    "reversed range": ["sweep --vz 5:1", "trim --weight-kg 2000:1000", "momentum --weight-kg 1 --vz 5:1",
                       "states --ratio 1:-1", "polar show naca0012 --alpha 10:0", "autorotation --collective 3:0"],
}


@pytest.mark.parametrize("mistake", SAME_MISTAKE, ids=SAME_MISTAKE)
def test_the_same_mistake_gets_the_same_code_and_message(run_helicalc_inprocess, tmp_path, mistake):
    code, expected, commands = SAME_MISTAKE[mistake]
    for args in commands:
        proc = run_helicalc_inprocess(*args, cwd=tmp_path)
        assert one_line(proc, code) == expected, args
        assert proc.stdout == ""


@pytest.mark.parametrize("mistake", UNPARSABLE, ids=UNPARSABLE)
def test_unparsable_text_is_a_one_line_usage_error(run_helicalc_inprocess, mistake):
    for command in UNPARSABLE[mistake]:
        args = command.split()
        option = next(a for a in reversed(args) if a.startswith("--"))
        line = one_line(run_helicalc_inprocess(*args), 2, option)
        assert line.startswith("error: ") and f"'helicalc {args[0]}" in line, line


def test_range_overflow_is_one_line_on_the_console(run_helicalc_many):
    """`helicalc sweep --vz=-1e308:1e308` was an OverflowError traceback, then typer's usage
    box of three lines: now one line and exit 2, for each range option."""
    procs = run_helicalc_many({opt: (("sweep", f"{opt}=-1e308:1e308"), None)
                               for opt in ("--vz", "--collective", "--rpm", "--altitude")})
    for opt, proc in procs.items():
        one_line(proc, 2, opt, "more than 1000000 points")


def test_no_arguments_still_print_the_help(run_helicalc):
    proc = run_helicalc()
    assert proc.returncode == 2 and "Commands:" in proc.stderr + proc.stdout


# ----------------------------------------------------------------------------- item 7: control characters

NASTY = "\u001b[31mRED\u001b]0;title\u0007\r\u202eX"
NASTY_TOML = NASTY.encode("unicode_escape").decode().replace("\\x1b", "\\u001b").replace("\\x07", "\\u0007")


def _assert_clean(text):
    for bad in (ESC, "\x07", "\r", "\u202e"):
        assert bad not in text, repr(text)


@pytest.fixture
def nasty_rotor(tmp_path, configs_dir):
    text = (configs_dir / "default.toml").read_text(encoding="utf-8")
    text = text.replace('name = "Generic light helicopter main rotor"', f'name = "{NASTY_TOML}"', 1)
    path = tmp_path / "nasty.toml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("args", [["hover"], ["sweep", "--vz", "0:1"], ["trim", "--weight-kg", "1000"],
                                  ["momentum", "--weight-kg", "1000"], ["check"]],
                         ids=["hover", "sweep", "trim", "momentum", "check"])
def test_a_rotor_name_with_escape_codes_is_escaped(run_helicalc_inprocess, nasty_rotor, args):
    proc = run_helicalc_inprocess(args[0], nasty_rotor, *args[1:])
    assert proc.returncode == 0, proc.stderr
    _assert_clean(proc.stdout + proc.stderr)
    assert "\\x1b[31mRED" in proc.stdout and "\\u202eX" in proc.stdout


def test_json_keeps_the_name_as_it_is(run_helicalc_inprocess, nasty_rotor):
    proc = run_helicalc_inprocess("hover", nasty_rotor, "--json")
    _assert_clean(proc.stdout)  # JSON escapes it itself
    assert json.loads(proc.stdout)["rotor"] == NASTY


def test_a_polar_name_with_escape_codes_is_escaped(run_helicalc_inprocess, tmp_path, repo_root):
    text = (repo_root / "polars" / "naca0012.csv").read_text(encoding="utf-8")
    text = text.replace("# name: NACA 0012", f"# name: {NASTY.replace(chr(13), '')}", 1)  # a CR ends the line
    path = tmp_path / "nasty.csv"
    path.write_text(text, encoding="utf-8")
    proc = run_helicalc_inprocess("polar", "show", path, "--alpha", "0:4:2")
    assert proc.returncode == 0, proc.stderr
    _assert_clean(proc.stdout + proc.stderr)
    assert "\\x1b[31mRED" in proc.stdout


@pytest.mark.parametrize("args", [
    ["sweep", "--vz", NASTY], ["hover", "--tip-loss", NASTY], ["hover", f"{NASTY}.toml"],
    ["polar", "show", NASTY], ["hover", "--collective", NASTY], ["polar", "convert", "naca0012", f"{NASTY}.txt"],
], ids=["range", "choice", "rotor-file", "polar-file", "number", "convert-target"])
def test_option_values_in_messages_are_escaped(run_helicalc_inprocess, tmp_path, args):
    proc = run_helicalc_inprocess(*args, cwd=tmp_path)
    assert proc.returncode in (1, 2), proc
    one_line(proc, proc.returncode)
    _assert_clean(proc.stderr)


# ----------------------------------------------------------------------------- Python warnings

def test_python_warnings_are_one_line_without_paths(run_helicalc_inprocess, tmp_path, repo_root):
    """A numpy warning from deep inside (here: a polar table ending below zero incidence,
    which the polar's extension divides by) is one line naming the warning, not the
    installation's paths and source lines."""
    lines = (repo_root / "polars" / "naca0012.csv").read_text(encoding="utf-8").splitlines()
    head = [line for line in lines if not line[:1].isdigit() and not line.startswith("-")]
    rows = [line for line in lines if line[:1] == "-"][:3]
    path = tmp_path / "negative.csv"
    path.write_text("\n".join(head + rows) + "\n", encoding="utf-8")
    proc = run_helicalc_inprocess("polar", "show", path)
    assert proc.returncode in (0, 1), proc
    for line in proc.stderr.strip().splitlines():
        assert line.startswith(("warning: ", "error: ")), proc.stderr
        if line.startswith("warning: "):
            assert "site-packages" not in line and "/" not in line.split("(")[-1], line


# ----------------------------------------------------------------------------- issue 22: no output replaces an input

def _rotor_files(folder, configs_dir, *names):
    text = (configs_dir / "default.toml").read_text(encoding="utf-8")
    for name in names:
        (folder / name).write_text(text, encoding="utf-8")
    return text


@pytest.mark.parametrize("args, option, target", [
    (["hover", "a.toml", "--junit", "a.toml"], "--junit", "a.toml"),
    (["hover", "a.toml", "--markdown", "a.toml"], "--markdown", "a.toml"),
    (["hover", "a.toml", "b.toml", "--junit", "b.toml"], "--junit", "b.toml"),
    (["hover", "a.toml", "broken.toml", "--junit", "a.toml"], "--junit", "a.toml"),
    (["hover", "a.toml", "--csv", "./a.toml"], "--csv", "./a.toml"),
    (["climb", "a.toml", "--flight", "b.toml", "--csv", "b.toml"], "--csv", "b.toml"),
    (["disc", "a.toml", "--speed", "60", "--csv", "a.toml"], "--csv", "a.toml"),
    (["sweep", "a.toml", "--vz", "0:2", "--csv", "link.toml"], "--csv", "link.toml"),
    (["hover", "a.toml", "--csv", "hard.toml"], "--csv", "hard.toml"),
])
def test_an_output_that_is_an_input_is_refused_before_anything_is_solved(run_helicalc, configs_dir, tmp_path, args,
                                                                         option, target):
    """The same file as an input (by name, through a symbolic or a hard link): exit 1, one
    line naming the option and the file, every input as it was (a1e610f wrote over it)."""
    text = _rotor_files(tmp_path, configs_dir, "a.toml", "b.toml")
    (tmp_path / "broken.toml").write_text("[rotor]\nblades = 0\n", encoding="utf-8")
    (tmp_path / "link.toml").symlink_to("a.toml")
    os.link(tmp_path / "a.toml", tmp_path / "hard.toml")
    proc = run_helicalc(*args, cwd=tmp_path)
    assert proc.returncode == 1, proc.stderr
    assert_one_line_error(proc, f"command line: {option}: {target} is also an input")
    assert proc.stdout == ""
    assert (tmp_path / "a.toml").read_text(encoding="utf-8") == text
    assert (tmp_path / "b.toml").read_text(encoding="utf-8") == text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.toml", "b.toml", "broken.toml", "hard.toml", "link.toml"]


def test_polar_convert_refuses_to_write_over_its_source(run_helicalc, repo_root, tmp_path):
    source = tmp_path / "naca.csv"
    run = run_helicalc("polar", "convert", "naca0012", "naca.csv", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    before = source.read_bytes()
    proc = run_helicalc("polar", "convert", "naca.csv", str(source), cwd=tmp_path)
    assert proc.returncode == 1
    assert_one_line_error(proc, f"command line: OUT: {source} is also an input of the command (IN naca.csv)")
    assert source.read_bytes() == before


def test_outputs_beside_their_inputs_and_to_devices_are_written(run_helicalc, configs_dir, tmp_path):
    """Only the same file is refused: another file, stdout ('-') and a device are written."""
    _rotor_files(tmp_path, configs_dir, "a.toml")
    proc = run_helicalc("hover", "a.toml", "--csv", "a.csv", "--junit", "a.xml", "--markdown", os.devnull,
                        cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "a.csv").read_text().startswith("source,")
    assert (tmp_path / "a.xml").read_text().startswith("<?xml")
    assert run_helicalc("hover", "a.toml", "--csv", "-", cwd=tmp_path).stdout.startswith("collective_deg")


@pytest.mark.parametrize("plot, shown", [("", "."), ("adir", "adir"), ("/dev/full", "/dev/full"),
                                         ("a.toml", "a.toml"), ("map.gif", "map.gif")])
@pytest.mark.parametrize("command", [["disc", "a.toml", "--speed", "60"], ["states", "a.toml"]])
def test_a_plot_without_an_image_suffix_is_a_usage_error(run_helicalc, configs_dir, tmp_path, command, plot,
                                                         shown):
    """Checked before anything else (matplotlib installed or not): exit 2, one line naming
    --plot and the allowed suffixes; nothing written (a1e610f wrote /dev/full.png, a hidden
    .png, adir.png)."""
    text = _rotor_files(tmp_path, configs_dir, "a.toml")
    (tmp_path / "adir").mkdir()
    proc = run_helicalc(*command, "--plot", plot, cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert_one_line_error(proc, "--plot", f"{shown}: ", "(allowed: .png, .pdf, .svg")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.toml", "adir"]
    assert list((tmp_path / "adir").iterdir()) == []
    assert (tmp_path / "a.toml").read_text(encoding="utf-8") == text
    assert not os.path.exists("/dev/full.png")


# ----------------------------------------------------------------------------- issue 22: signals as a file is made

SIGNAL_AS_TEMPORARY_FILE_IS_MADE = """
import os, signal, sys, tempfile
made = tempfile.mkstemp
def mkstemp(*args, **kwargs):
    made_file = made(*args, **kwargs)
    os.kill(os.getpid(), signal.{name})
    return made_file
tempfile.mkstemp = mkstemp
sys.argv[0] = "helicalc"
from helicalc.cli import run
run()
"""


@pytest.mark.parametrize("signame", ["SIGTERM", "SIGINT"])
@pytest.mark.parametrize("args", [
    ["sweep", "a.toml", "--vz", "0:2", "--stations", "10", "--csv", "out.csv"],
    ["hover", "a.toml", "--stations", "10", "--junit", "out.xml"],
    ["hover", "a.toml", "--stations", "10", "--markdown", "out.md"],
    ["hover", "a.toml", "b.toml", "--jobs", "2", "--stations", "10", "--csv", "out.csv"],
], ids=["sweep-csv", "junit", "markdown", "batch-csv"])
def test_a_signal_as_the_temporary_file_is_made_leaves_nothing(cli_env, configs_dir, tmp_path, args, signame):
    """A real signal sent the instant the temporary output file exists (tempfile.mkstemp has
    just made it): the handler is already in place, so the file is removed and the command ends
    with the signal's status (143, or 130 quietly for Ctrl-C). a1e610f left it behind: its
    handler was installed after the file was made, and it had none for SIGINT."""
    import sys

    _rotor_files(tmp_path, configs_dir, "a.toml", "b.toml")
    proc = subprocess.run([sys.executable, "-c", SIGNAL_AS_TEMPORARY_FILE_IS_MADE.format(name=signame), *args],
                          cwd=tmp_path, env=cli_env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 128 + getattr(signal, signame), proc.stderr
    assert "Traceback" not in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.toml", "b.toml"]


@pytest.mark.parametrize("signame", ["SIGTERM", "SIGINT"])
def test_signals_at_any_moment_of_a_run_leave_no_temporary_file(helicalc_exe, cli_env, configs_dir, tmp_path,
                                                                 signame):
    """A loop of real signals sent at spread moments of short runs that write a CSV file and
    a JUnit report (12 trials, or 10 s): whatever the moment, no temporary file is left."""
    import random

    _rotor_files(tmp_path, configs_dir, "a.toml")
    rng = random.Random(22)
    started, trials = time.monotonic(), 0
    while trials < 12 and time.monotonic() - started < 10:
        trials += 1
        proc = subprocess.Popen([helicalc_exe, "sweep", "a.toml", "--vz", "0:20", "--stations", "10", "--csv",
                                 "out.csv", "--junit", "out.xml"], cwd=tmp_path, env=cli_env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        time.sleep(rng.uniform(0.2, 0.9))
        proc.send_signal(getattr(signal, signame))
        _, err = proc.communicate(timeout=30)
        # -signum: the signal came while Python was still starting, before any file could exist
        assert proc.returncode in (0, 128 + getattr(signal, signame), -getattr(signal, signame)), err
        assert b"Traceback" not in err or proc.returncode < 0
        names = {p.name for p in tmp_path.iterdir()}
        assert names <= {"a.toml", "out.csv", "out.xml"}, names  # each file whole or absent
        for name in ("out.csv", "out.xml"):
            (tmp_path / name).unlink(missing_ok=True)
    assert trials >= 3


def test_an_output_that_is_a_polar_the_rotor_file_names_is_refused(run_helicalc, configs_dir, tmp_path):
    """The polar file a rotor file reads (airfoil = "my.csv", beside it) is an input too."""
    assert run_helicalc("polar", "convert", "naca0012", "my.csv", cwd=tmp_path).returncode == 0
    polar = (tmp_path / "my.csv").read_bytes()
    text = (configs_dir / "default.toml").read_text(encoding="utf-8")
    assert text.count('airfoil = "naca0012"') >= 1
    (tmp_path / "p.toml").write_text(text.replace('airfoil = "naca0012"', 'airfoil = "my.csv"'), encoding="utf-8")
    for args in (["hover", "p.toml", "--csv", "my.csv"], ["hover", "p.toml", "--markdown", "./my.csv"]):
        proc = run_helicalc(*args, cwd=tmp_path)
        assert proc.returncode == 1
        assert_one_line_error(proc, "is also an input of the command (the polar of ROTOR p.toml: my.csv)")
        assert (tmp_path / "my.csv").read_bytes() == polar


def test_a_python_warning_is_one_line_with_its_text(capsys):
    from helicalc.cli import _show_warning

    _show_warning(RuntimeWarning("invalid value encountered in divide"), RuntimeWarning, "/x/y/forward.py", 93)
    assert capsys.readouterr().err == ("warning: invalid value encountered in divide (RuntimeWarning in "
                                       "forward.py:93)\n")
