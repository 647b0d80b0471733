"""Ctrl-C and shutdown, in fresh interpreters that imported nothing but wmr: a run on any thread
raises KeyboardInterrupt within a second of a SIGINT, nothing hangs and nothing aborts."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from conftest import SOURCE_DIR

# A kinematic run of 999,000 controller steps: a few seconds, far longer than a stop may take.
# Nothing but wmr is imported first (not numpy): the deadlock of pybind11's numpy set-up once
# needed exactly that.
PRELUDE = """
import os, signal, sys, threading, time
import wmr
LONG = wmr.load("scenarios/mixed.yaml", set={"duration": 999, "controller.dt": 0.001})
def started():
    print("started", flush=True)
"""

# How long a stop may take, from the signal to the KeyboardInterrupt.
WITHIN_S = 1.0


def child(body):
    """A fresh interpreter running PRELUDE then `body`, its output piped, in its own process
    group as a job in a shell is."""
    script = textwrap.dedent(PRELUDE) + textwrap.dedent(body)
    return subprocess.Popen([sys.executable, "-c", script], cwd=SOURCE_DIR, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)


def interrupt_after_start(process, signals=1, pause_s=0.3):
    """Waits for the child's "started", lets its work get going, sends SIGINT `signals` times
    (50 ms apart) to its process group (a terminal's Ctrl-C) and returns the time of the first
    (time.monotonic, which the child's clock shares) with the rest of its output."""
    line = process.stdout.readline()
    assert line == "started\n", line + process.stderr.read()
    time.sleep(pause_s)
    sent = time.monotonic()
    for i in range(signals):
        if i:
            time.sleep(0.05)
        os.killpg(process.pid, signal.SIGINT)
    try:
        out, err = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        pytest.fail(f"the child hung after Ctrl-C:\n{out}\n{err}")
    return sent, out, err


def expect_interrupted_in_time(process, pause_s=0.3):
    """Interrupts `process` once it started, and checks that it caught KeyboardInterrupt
    within WITHIN_S: the body prints "interrupted" and time.monotonic() when it does."""
    sent, out, err = interrupt_after_start(process, pause_s=pause_s)
    assert process.returncode == 0, err
    word, at = out.split()
    assert word == "interrupted", out
    assert float(at) - sent < WITHIN_S


ON_A_THREAD = """
outcome = {{}}
over = threading.Event()
def work():
    try:
        {call}
        outcome["result"] = "finished"
    except KeyboardInterrupt:
        outcome["result"] = "interrupted"
    outcome["at"] = time.monotonic()
    over.set()
worker = threading.Thread(target=work)
worker.start()
started()
try:
    worker.join()
    main = "not interrupted"
except KeyboardInterrupt:
    main = "interrupted"
# Not join() again: Python 3.11 takes a thread whose join() was interrupted for ended.
over.wait(timeout=30)
print(main, outcome.get("result", "running"), outcome.get("at", 0))
"""


@pytest.mark.parametrize("call", [
    "wmr.run(LONG, plants='kinematic')",
    "wmr.run(LONG, plants='kinematic', controller=lambda t, pose, ref: (1.0, 1.0))",
    "wmr.compare(LONG, plants='kinematic')",
    "wmr.sweep(LONG, 'controller.k_l', [-1, -2, -3, -4], plants='kinematic')",
], ids=["run", "python-controller", "compare", "sweep"])
def test_ctrl_c_stops_a_run_on_another_thread_within_a_second(call):
    process = child(ON_A_THREAD.format(call=call))
    sent, out, err = interrupt_after_start(process)
    assert process.returncode == 0, err
    main, result, at = out.split()
    assert (main, result) == ("interrupted", "interrupted"), out + err
    assert float(at) - sent < WITHIN_S, out


@pytest.mark.parametrize("controller", ["None", "lambda t, pose, ref: (1.0, 1.0)"],
                         ids=["native", "python-controller"])
def test_the_interpreter_ends_cleanly_under_a_daemon_thread_that_runs(controller):
    # The main thread ends while a daemon thread is in a run: a thread that asks for the GIL
    # during the shutdown is ended by a forced unwind, which once aborted the process.
    process = child(f"""
        worker = threading.Thread(target=wmr.run, daemon=True,
                                  args=(LONG, "kinematic", {controller}))
        worker.start()
        started()
        time.sleep(0.3)
        """)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert "terminate called" not in err


def test_a_second_ctrl_c_on_a_daemon_run_does_not_abort():
    process = child("""
        worker = threading.Thread(target=wmr.run, daemon=True,
                                  args=(LONG, "kinematic", lambda t, pose, ref: (1.0, 1.0)))
        worker.start()
        started()
        worker.join()
        """)
    _, _, err = interrupt_after_start(process, signals=2)
    # Python ends on an uncaught KeyboardInterrupt by SIGINT to itself: -2, never SIGABRT.
    assert process.returncode == -signal.SIGINT, err
    assert "terminate called" not in err


SWEEP = """
values = [-1 - i / 10 for i in range(40)]
started()
try:
    wmr.sweep(LONG.with_set({{"duration": 200}}), "controller.k_l", values, plants="kinematic",
              jobs=2)
    print("finished", time.monotonic())
except KeyboardInterrupt:
    print("interrupted", time.monotonic())
"""


@pytest.mark.parametrize("signals", [1, 2], ids=["once", "twice"])
def test_ctrl_c_stops_a_sweep_without_waiting_for_its_runs(signals):
    # 40 runs of about half a second on two threads: waiting for them would take 10 s.
    process = child(SWEEP.format())
    if signals == 1:
        expect_interrupted_in_time(process)
    else:
        sent, _, err = interrupt_after_start(process, signals=signals)
        ended = time.monotonic()
        assert "terminate called" not in err
        # The second Ctrl-C may land in the except clause (an uncaught KeyboardInterrupt, which
        # Python ends by SIGINT to itself), but it never aborts, and the process is gone soon.
        assert process.returncode in (0, -signal.SIGINT), err
        assert ended - sent < 2 * WITHIN_S


KEPT_SWEEP = """
import concurrent.futures
values = [-1 - i / 10 for i in range(12)]
executor = concurrent.futures.ThreadPoolExecutor(2) if {executor} else None
started()
try:
    wmr.sweep(LONG.with_set({{"duration": 100}}), "controller.k_l", values, plants="kinematic",
              jobs=2, out={out!r}, plots=False, executor=executor)
    print("finished")
except KeyboardInterrupt:
    print("interrupted")
"""


@pytest.mark.parametrize("executor", [False, True], ids=["threads", "executor"])
def test_an_interrupted_sweep_keeps_its_finished_runs_as_the_command_line_does(tmp_path,
                                                                            executor):
    # 12 runs of about a quarter of a second, two at a time: some are done after a second.
    out = tmp_path / "sweep"
    process = child(KEPT_SWEEP.format(executor=executor, out=str(out)))
    _, stdout, err = interrupt_after_start(process, pause_s=1.0)
    assert stdout == "interrupted\n", err
    rows = (out / "sweep.csv").read_text().splitlines()[1:]
    finished = [row for row in rows if not row.endswith(",interrupted")]
    assert len(rows) == 12 and 0 < len(finished) < 12, rows
    assert (f"wmr: interrupted: {len(finished)} of 12 sweep runs finished and were kept in "
            f"{out}/; sweep.csv marks the rest interrupted") in err
    folders = sorted(p.name for p in out.iterdir() if p.is_dir())
    assert len(folders) == len(finished)
    assert not [p for p in out.iterdir() if p.name.endswith(".partial")]
    for folder in folders:
        assert (out / folder / "kinematic.csv").is_file()


def test_ctrl_c_stops_the_validation_of_a_large_sweep():
    process = child("""
        values = [-1 - i / 100000 for i in range(30000)]
        started()
        try:
            wmr.sweep(LONG, "controller.k_l", values, plants="kinematic")
            print("finished", time.monotonic())
        except KeyboardInterrupt:
            print("interrupted", time.monotonic())
        """)
    expect_interrupted_in_time(process, pause_s=0.5)


def test_the_thread_pool_pattern_of_the_docs_stops_within_a_second():
    # docs/python.md's own pool: queued runs are cancelled, running ones stop, and one that a
    # worker takes up just after the Ctrl-C (here each job works 0.3 s in Python first) stops
    # at once, as it counts from the pool's mark.
    process = child("""
        from concurrent.futures import ThreadPoolExecutor
        scenarios = [LONG.with_set({"controller.k_l": -1 - i / 10}) for i in range(20)]
        def job(scenario):
            time.sleep(0.3)
            return wmr.run(scenario, plants="kinematic", interrupts_since=since)
        started()
        since = wmr.interrupt_mark()
        pool = ThreadPoolExecutor(max_workers=2)
        try:
            results = list(pool.map(job, scenarios))
            print("finished", time.monotonic())
        except KeyboardInterrupt:
            pool.shutdown(cancel_futures=True)
            print("interrupted", time.monotonic())
        """)
    expect_interrupted_in_time(process, pause_s=0.2)


def test_runs_on_daemon_threads_are_stopped_before_the_interpreter_shuts_down():
    # A controller busy in Python code when the shutdown began was ended inside the
    # interpreter, and its frames' objects then crashed the process (1 exit in 20 to 60).
    # The module stops such runs at exit first: they raise SystemExit, which ends a thread
    # quietly, and the shutdown goes on without them.
    process = child("""
        def busy(t, pose, ref):
            total = 0
            for i in range(20000):
                total += i
            return (1.0, 1.0)
        def work():
            try:
                wmr.run(LONG, "kinematic", busy)
            except SystemExit as stopped:
                print("stopped:", stopped, flush=True)
                raise
        threading.Thread(target=work, daemon=True).start()
        started()
        time.sleep(0.3)
        """)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert "stopped: wmr: the run stopped because the interpreter exits" in out, out + err


def test_a_sweep_on_a_daemon_thread_does_not_hold_the_exit():
    # The sweep's workers were a ThreadPoolExecutor's, which the interpreter joins at exit: a
    # sweep on a daemon thread held it until its last run (58 s). Its workers are daemon
    # threads now, stopped at exit with every other run.
    process = child("""
        values = [-1 - i / 10 for i in range(40)]
        worker = threading.Thread(target=wmr.sweep, daemon=True,
                                  args=(LONG.with_set({"duration": 200}), "controller.k_l",
                                        values, "kinematic"))
        worker.start()
        started()
        time.sleep(0.3)
        """)
    assert process.stdout.readline() == "started\n"
    began = time.monotonic()
    _, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert time.monotonic() - began < 0.3 + 3 * WITHIN_S, err


def test_ctrl_c_is_left_to_a_handler_of_the_users_and_to_chained_handlers():
    # A handler of the user's that does not raise: a run on another thread goes on. Then
    # faulthandler (which chains to the handler before it) in front of the module's: once the
    # two called each other without end, and the process died of a stack overflow.
    process = child("""
        import faulthandler
        heard = []
        signal.signal(signal.SIGINT, lambda number, frame: heard.append(number))
        short = LONG.with_set({"duration": 200})
        worker = threading.Thread(target=wmr.run, args=(short, "kinematic"))
        worker.start()
        started()
        time.sleep(0.5)
        worker.join()
        print("heard", len(heard), flush=True)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        wmr.run(short, plants="kinematic")
        faulthandler.register(signal.SIGINT, chain=True)
        wmr.run(short, plants="kinematic")
        print("chained", flush=True)
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
        """)
    _, out, err = interrupt_after_start(process, pause_s=0.2)
    assert process.returncode == 0, err
    assert out.split("\n")[:3] == ["heard 1", "chained", "interrupted"], out + err


def test_a_sweep_in_a_fresh_interpreter_does_not_hang():
    # The README's example, with nothing imported before wmr: pybind11 2.10's numpy set-up
    # deadlocked when two threads made the first arrays at once.
    for _ in range(3):
        done = subprocess.run(
            [sys.executable, "-c", "import wmr\n"
             "r = wmr.sweep('scenarios/mixed.yaml', 'controller.k_theta', [-1, -5, -10, -35],"
             " plants='kinematic')\nprint(len(r))"],
            cwd=SOURCE_DIR, capture_output=True, text=True, timeout=60, check=False)
        assert (done.returncode, done.stdout) == (0, "4\n"), done.stderr
