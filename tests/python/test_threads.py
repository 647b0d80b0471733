"""Native runs release the GIL: threads run them side by side."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import wmr

# Long enough (500 000 steps, most of a second; the second run starts 0.2 s in) that overlap
# is not an accident of timing.
LONG = {"duration": 500, "controller.dt": 0.001}


def test_python_keeps_running_while_a_native_run_does():
    scenario = wmr.load("scenarios/mixed.yaml", set=LONG)
    finished = threading.Event()
    counted = []

    def count_while_running():
        ticks = 0
        while not finished.is_set():
            ticks += 1
        counted.append(ticks)

    counter = threading.Thread(target=count_while_running)
    counter.start()
    wmr.run(scenario, plants="kinematic")
    finished.set()
    counter.join()
    # Had the run held the GIL, the counter would have had only its switch intervals.
    assert counted[0] > 10_000


def test_runs_on_threads_overlap_in_time():
    scenario = wmr.load("scenarios/mixed.yaml", set=LONG)
    spans = []

    def timed_run(delay_s):
        time.sleep(delay_s)
        start = time.monotonic()
        wmr.run(scenario, plants="kinematic")
        spans.append((start, time.monotonic()))

    cpu_start, wall_start = time.process_time(), time.monotonic()
    with ThreadPoolExecutor(max_workers=2) as pool:
        # The second starts once the first is surely in its run.
        list(pool.map(timed_run, [0.0, 0.2]))
    ratio = (time.process_time() - cpu_start) / (time.monotonic() - wall_start)
    print(f"CPU time over wall time for two runs on two threads: {ratio:.2f}")
    (a_start, a_end), (b_start, b_end) = sorted(spans)
    # Had the first run held the GIL, the second thread could not have woken from its sleep,
    # let alone started its run, before the first ended.
    assert b_start < a_end
