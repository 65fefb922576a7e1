#!/usr/bin/env python3
"""Runs every performance figure of the stack and prints one table.

    cmake --build build --target bench-table          (or: run_table.py BUILD SOURCE)
    cmake --build build --target bench-latency-long   (one hour at 10 Hz under load)

Figures: simulator physics steps per second (bench_simulator); lockstep missions per second
of the normal scenario with --jobs 1 and 2 (bench_lockstep); sensor-to-actuator latency through
the real processes over DDS, idle and with a CPU hog on every core (bench_chain_latency,
stress-ng), beside the machine's floor for the same wake-ups without DDS (bench_wake_floor);
the largest time-warp factor of the full DDS stack (usv-stack) with zero deadline misses and
gateway trips, with its outcomes checked against the lockstep runs of the same seeds
(usv-campaign); planner p99 (bench_planner); recorder messages per second (bench_recorder,
when the build has it); sim-gap seconds for a 900 s log (bench_simgap).
"""
import argparse
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time


def load():
    one, five, _ = os.getloadavg()
    return f"load {one:.1f}/{five:.1f} (1/5 min) on {os.cpu_count()} cores"


def say(text):
    print(f"[bench-table] {text}", flush=True)


def benchmark_run(binary, *arguments):
    """Runs a Google Benchmark executable: its benchmarks by name, and what it printed before
    the JSON (bench_recorder prints the figures of a stack run there)."""
    out = subprocess.run([binary, "--benchmark_format=json", *arguments], check=True,
                         capture_output=True, text=True).stdout
    start = out.find("\n{") + 1 if not out.startswith("{") else 0
    return {b["name"]: b for b in json.loads(out[start:])["benchmarks"]}, out[:start]


def benchmark_json(binary, *arguments):
    """Runs a Google Benchmark executable and returns its benchmarks by name."""
    return benchmark_run(binary, *arguments)[0]


def repeated_counter(binary, name_filter, counter, repetitions):
    """One benchmark run `repetitions` times: its counter in each repetition, sorted. A noisy
    machine only ever adds time, so the spread of the repetitions is shown beside the median."""
    out = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_filter={name_filter}",
                          f"--benchmark_repetitions={repetitions}"], check=True,
                         capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    return sorted(b[counter] for b in runs)


def lockstep_instructions(bin_dir, source, runs=20):
    """Instructions per 300 s of lockstep mission, counted by callgrind over `runs` normal
    missions (the missions only, not the start-up): a figure that, unlike the CPU time, does
    not move with what else the machine runs. None when valgrind is not installed."""
    if shutil.which("valgrind") is None:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        result = subprocess.run(
            ["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp}/callgrind.out",
             "--toggle-collect=usv::lockstep::run_mission(*",
             os.path.join(bin_dir, "usv-campaign"), "--scenario",
             os.path.join(source, "config/scenarios/normal.yaml"), "--runs", str(runs),
             "--jobs", "1", "--json", f"{tmp}/campaign.json", "--quiet"],
            check=True, capture_output=True, text=True)
        collected = [line for line in result.stderr.splitlines() if "Collected :" in line]
        if not collected:
            raise RuntimeError("callgrind printed no instruction count:\n" + result.stderr)
        instructions = int(collected[-1].split(":")[-1].strip().replace(",", ""))
        with open(f"{tmp}/campaign.json") as f:
            simulated_s = sum(run["time_s"] for run in json.load(f)["runs"])
    return instructions / simulated_s * 300.0


class CpuHog:
    """stress-ng with one CPU worker per core, for as long as the block runs."""

    def __enter__(self):
        if shutil.which("stress-ng") is None:
            raise RuntimeError("stress-ng is not installed (deploy/packages.txt lists it)")
        self.process = subprocess.Popen(
            ["stress-ng", "--cpu", str(os.cpu_count()), "--cpu-method", "matrixprod",
             "--timeout", "0"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(2.0)
        return self

    def __exit__(self, *exc):
        self.process.send_signal(signal.SIGTERM)
        self.process.wait(timeout=30)


def probe_output(command):
    """Runs a whole-process probe (bench_chain_latency, bench_wake_floor) and returns what it
    and the services it starts printed. The probe's own lines on stderr (its progress, a
    warning such as no SCHED_FIFO) are shown as they come; an error names everything."""
    name = os.path.basename(command[0]) + ":"
    lines = []
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True) as process:
        for line in process.stdout:
            lines.append(line)
            if line.startswith(name):
                say(line.rstrip())
    out = "".join(lines)
    if process.returncode != 0:
        raise RuntimeError(f"{command[0]} exited with {process.returncode}:\n{out}")
    return out


def chain_latency(bin_dir, source, loops, rate, rt_priority=0, stages=False, transport="profile",
                  clock_lead=0.5):
    command = [os.path.join(bin_dir, "bench_chain_latency"), "--scenario",
               os.path.join(source, "config/scenarios/normal.yaml"), "--loops", str(loops),
               "--rate", str(rate), "--clock-lead", str(clock_lead)]
    if rt_priority:
        command += ["--rt-priority", str(rt_priority)]
    if stages:
        command += ["--stages"]
    command += ["--transport", transport]
    out = probe_output(command)
    match = re.search(r"loops_measured=(\S+) unanswered=(\S+) p50_ms=(\S+) p99_ms=(\S+) "
                      r"p999_ms=(\S+) max_ms=(\S+) over_100ms=(\S+) deadline_misses=(\S+) "
                      r"gateway_trips=(\S+)", out)
    if not match:
        raise RuntimeError("bench_chain_latency printed no figures:\n" + out)
    keys = ["loops", "unanswered", "p50", "p99", "p999", "max", "over_100ms", "misses", "trips"]
    figures = dict(zip(keys, (float(v) for v in match.groups())))
    by_service = re.search(r"deadline misses by service: (.*)", out)
    figures["by_service"] = by_service.group(1).strip() if by_service else ""
    figures["stages"] = re.findall(r"^  (\S+)\s+p50 (\S+)\s+p99 (\S+) ms", out, re.M)
    stalls = re.search(r"machine_stalls=(\S+) longest_stall_ms=(\S+) misses_after_stalls=(\S+) "
                       r"probe_realtime=(\S+)", out)
    figures["stalls"] = (f"; {stalls.group(1)} machine stalls seen by a probe above the chain "
                         f"(longest {stalls.group(2)} ms), {stalls.group(3)} misses right after "
                         f"one" + ("" if stalls.group(4) == "1" else " (probe not real-time)")
                         if stalls else "")
    return figures


def wake_floor(bin_dir, loops, rate, rt_priority=0):
    """bench_wake_floor: the chain's six cross-process wake-ups with no DDS and no work."""
    command = [os.path.join(bin_dir, "bench_wake_floor"), "--loops", str(loops), "--rate",
               str(rate)]
    if rt_priority:
        command += ["--rt-priority", str(rt_priority)]
    out = probe_output(command)
    match = re.search(r"loops_measured=(\S+) lost=(\S+) p50_ms=(\S+) p99_ms=(\S+) "
                      r"p999_ms=(\S+) max_ms=(\S+)", out)
    if not match:
        raise RuntimeError("bench_wake_floor printed no figures:\n" + out)
    return dict(zip(["loops", "lost", "p50", "p99", "p999", "max"],
                    (float(v) for v in match.groups())))


def stack_run(bin_dir, source, warp, seed, folder, rt_priority):
    """One mission of the full DDS stack at a time warp: outcome, attempts, time, misses."""
    command = [os.path.join(bin_dir, "usv-stack"), "--scenario",
               os.path.join(source, "config/scenarios/normal.yaml"), "--time-warp", str(warp),
               "--seed", str(seed), "--domain", str(100 + seed % 50),
               "--record", os.path.join(folder, f"warp{warp}-seed{seed}.mcap"),
               "--max-wall", "900"]
    if rt_priority:
        command += ["--rt-priority", str(rt_priority)]
    out = subprocess.run(command, capture_output=True, text=True).stdout
    outcome = re.search(r"OUTCOME: ([^,]+), (\d+) attempt\(s\), ([\d.]+) s simulated in "
                        r"([\d.]+) s wall", out)
    # usv-stack's own count, taken while the mission ran. The services' "deadline missed ...
    # (total N)" lines after it stopped (their inputs end with the simulator) are not misses
    # of the mission, and their output can come before this line.
    summary = re.search(r"deadline misses: (.*\(total (\d+)\))", out)
    trips = re.search(r"gateway trips (\d+)", summary.group(1)) if summary else None
    terminal = re.findall(r"t=\s*([\d.]+) s\s+\S+ -> (RECOVERED|SAFE_STOP)", out)
    if not outcome or not summary:
        raise RuntimeError(f"usv-stack at warp {warp}, seed {seed} printed no outcome:\n" + out)
    return {"recovered": outcome.group(1) == "RECOVERED", "attempts": int(outcome.group(2)),
            "time_s": float(terminal[-1][0]) if terminal else float(outcome.group(3)),
            "wall_s": float(outcome.group(4)), "misses": int(summary.group(2)),
            "trips": int(trips.group(1)) if trips else 0,
            "by_service": summary.group(1).strip()}


def lockstep_reference(bin_dir, source, seeds, folder):
    path = os.path.join(folder, "lockstep.json")
    subprocess.run([os.path.join(bin_dir, "usv-campaign"), "--scenario",
                    os.path.join(source, "config/scenarios/normal.yaml"), "--runs",
                    str(len(seeds)), "--seed", str(seeds[0]), "--json", path, "--quiet"],
                   check=True, capture_output=True)
    with open(path) as f:
        runs = json.load(f)["runs"]
    return {r["seed"]: {"recovered": r["recovered"], "attempts": r["attempts"],
                        "time_s": r["time_s"]} for r in runs}


def same_outcomes(stack, reference, time_tolerance_s):
    """Per seed: the same outcome and number of attempts, the time to it within tolerance."""
    for seed, s in stack.items():
        r = reference[seed]
        if s["recovered"] != r["recovered"] or s["attempts"] != r["attempts"]:
            return False
        if abs(s["time_s"] - r["time_s"]) > time_tolerance_s:
            return False
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("build")
    parser.add_argument("source")
    parser.add_argument("--loops", type=int, default=36000, help="latency loops per case")
    parser.add_argument("--rate", type=float, default=200.0,
                        help="nav samples per wall second in the latency runs")
    parser.add_argument("--warps", default="20,40,80,160", help="time-warp factors to try")
    parser.add_argument("--seeds", type=int, default=3, help="missions per time-warp factor")
    parser.add_argument("--rt-priority", type=int, default=20,
                        help="SCHED_FIFO priority of the services where the table says so "
                             "(as the systemd units run them); 0: never")
    parser.add_argument("--sections", default="sim,lockstep,latency,warp,planner,recorder,simgap",
                        help="which parts of the table to run (comma-separated; default all)")
    parser.add_argument("--long-latency", action="store_true",
                        help="only the one-hour run: 36,000 loops at 10 Hz under load")
    parser.add_argument("--long-loops", type=int, default=36000,
                        help="loops of the --long-latency run (36,000: one hour)")
    parser.add_argument("--long-transport", default="udp", choices=["udp", "profile"],
                        help="DDS transport of the --long-latency run: udp, loopback UDP only as "
                             "the systemd units run (deploy/systemd says why), or profile, the "
                             "QoS file's shared memory and UDP")
    parser.add_argument("--clock-lead", type=float, default=0.5,
                        help="how far (a fraction of the loop period) each sim/clock sample "
                             "leads its nav sample in the latency runs: the vessel has no clock "
                             "message, whose wakes of every service would otherwise meet the "
                             "chain's first hop (bench_chain_latency --help); one row shows 0")
    args = parser.parse_args()
    bin_dir = os.path.join(args.build, "bin")
    sections = set(args.sections.split(","))
    unknown = sections - {"sim", "lockstep", "latency", "warp", "planner", "recorder", "simgap"}
    if unknown:
        parser.error(f"--sections: unknown {', '.join(sorted(unknown))}")
    rows = []

    def row(figure, value, target="", met=None):
        verdict = "" if met is None else ("met" if met else "MISSED")
        rows.append((figure, value, target, verdict))
        say(f"{figure}: {value} {target} {verdict}")

    say(f"{load()}, {os.cpu_count()} cores")
    if args.long_latency:
        with CpuHog():
            lat = chain_latency(bin_dir, args.source, args.long_loops, 10.0, args.rt_priority,
                                transport=args.long_transport, clock_lead=args.clock_lead)
        transport = "UDP only" if args.long_transport == "udp" else "shared memory and UDP"
        row(f"latency {args.long_loops / 600.0:g} min at 10 Hz, CPU hog on every core, "
            f"SCHED_FIFO {args.rt_priority}, {transport}",
            f"p50 {lat['p50']:.2f} / p99 {lat['p99']:.2f} / p99.9 {lat['p999']:.2f} / max "
            f"{lat['max']:.2f} ms, {lat['misses']:.0f} deadline misses ({lat['by_service']}), "
            f"{lat['trips']:.0f} gateway trips, {lat['unanswered']:.0f} unanswered{lat['stalls']}",
            "0 misses",
            lat["misses"] == 0 and lat["unanswered"] == 0)
    else:
        if "sim" in sections:
            sim = benchmark_json(os.path.join(bin_dir, "bench_simulator"))
            for name, label in (("BM_SimulatorBareModel", "bare model"),
                                ("BM_SimulatorEveryEffect", "every effect")):
                row(f"simulator physics steps/s ({label})",
                    f"{sim[name]['physics_steps_per_s']:.3g}")

        if "lockstep" in sections:
            bench = os.path.join(bin_dir, "bench_lockstep")
            lock = benchmark_json(bench, "--benchmark_filter=BM_LockstepCampaign")
            one = lock["BM_LockstepCampaign/jobs:1/min_time:3.000/real_time"]
            two = lock["BM_LockstepCampaign/jobs:2/min_time:3.000/real_time"]
            row("lockstep missions/s, normal, --jobs 1", f"{one['missions_per_s']:.0f}")
            row("lockstep missions/s, normal, --jobs 2", f"{two['missions_per_s']:.0f}")
            # One mission per iteration on this thread: its CPU time (the work, whatever else the
            # machine runs), five times over, judged on the median; and the campaign's wall time.
            ms300 = repeated_counter(bench, "^BM_LockstepMission", "ms_per_300s_mission", 5)
            median = statistics.median(ms300)
            row("lockstep ms per 300 s mission, one core (CPU time, median of 5 / wall)",
                f"{median:.2f} (runs {ms300[0]:.2f}-{ms300[-1]:.2f}) / "
                f"{one['ms_per_300s_mission']:.2f} ms ({300e3 / median:.3g}x real time in CPU "
                f"time)", "<= 3 ms", median <= 3.0)
            instructions = lockstep_instructions(bin_dir, args.source)
            row("lockstep instructions per 300 s mission (callgrind, 20 normal missions)",
                "valgrind is not installed" if instructions is None else f"{instructions:.3g}")
            ratio = two["realtime_factor"] / one["realtime_factor"]
            row("lockstep scaling --jobs 2 / --jobs 1 (wall)", f"{ratio:.2f}x", ">= 1.8x",
                ratio >= 1.8)

        rt = args.rt_priority
        if "latency" in sections:
            say(f"latency without hog: {load()}")
            lead = args.clock_lead
            idle = chain_latency(bin_dir, args.source, args.loops, args.rate, clock_lead=lead)
            idle_rt = (chain_latency(bin_dir, args.source, args.loops, args.rate, rt,
                                     clock_lead=lead) if rt else None)
            # The systemd units' transport (loopback UDP only; deploy/systemd says why).
            idle_udp = chain_latency(bin_dir, args.source, args.loops, args.rate, rt,
                                     transport="udp", clock_lead=lead)
            # The same with the clock sample at the nav sample's instant, as usv-simulator
            # publishes them: what the simulation stack's own clock adds (not judged).
            idle_udp_clock = (chain_latency(bin_dir, args.source, args.loops, args.rate, rt,
                                            transport="udp", clock_lead=0.0)
                              if lead != 0.0 else None)
            floor_idle = wake_floor(bin_dir, args.loops, args.rate, rt)
            with CpuHog():
                say(f"latency with a CPU hog on every core: {load()}")
                hog = chain_latency(bin_dir, args.source, args.loops, args.rate, clock_lead=lead)
                hog_rt = (chain_latency(bin_dir, args.source, args.loops, args.rate, rt,
                                        clock_lead=lead) if rt else None)
                floor_hog = wake_floor(bin_dir, args.loops, args.rate, rt)
            fifo = f", SCHED_FIFO {rt}" if rt else ""
            cases = [("no hog", idle, 1.0), (f"no hog, SCHED_FIFO {rt}", idle_rt, 1.0),
                     (f"no hog{fifo}, UDP only", idle_udp, 1.0),
                     (f"no hog{fifo}, UDP only, clock sample at the nav sample's instant",
                      idle_udp_clock, None),
                     ("CPU hog", hog, 5.0), (f"CPU hog, SCHED_FIFO {rt}", hog_rt, 5.0)]
            for label, lat, limit in (c for c in cases if c[1] is not None):
                row(f"nav->jet demand latency, {label} ({lat['loops']:.0f} loops)",
                    f"p50 {lat['p50']:.3f} / p99 {lat['p99']:.3f} / p99.9 {lat['p999']:.3f} / "
                    f"max {lat['max']:.2f} ms; {lat['misses']:.0f} deadline misses, "
                    f"{lat['unanswered']:.0f} unanswered{lat['stalls']}",
                    "" if limit is None else f"p99 <= {limit:g} ms",
                    None if limit is None else lat["p99"] <= limit)

            # The machine's share: the same six wake-ups with no DDS and no work. No target:
            # the chain cannot be faster than this on the machine, whatever the software does.
            for label, floor in (("no hog", floor_idle), ("CPU hog", floor_hog)):
                row(f"machine floor: 6 cross-process wake-ups, no DDS, {label}"
                    f"{fifo} ({floor['loops']:.0f} loops)",
                    f"p50 {floor['p50']:.3f} / p99 {floor['p99']:.3f} / p99.9 "
                    f"{floor['p999']:.3f} / max {floor['max']:.2f} ms")

            # Where the time goes: when each intermediate topic reaches the probe (its extra readers
            # cost the writers a delivery each, so this run is not one of the figures above).
            staged = chain_latency(bin_dir, args.source, 3000, args.rate, rt, stages=True,
                                   clock_lead=lead)
            row(f"nav->jet by hop, no hog{fifo}, p50 (p99) ms after the nav sample",
                ", ".join(f"{name} {p50} ({p99})" for name, p50, p99 in staged["stages"]) +
                f", jet/thrust_demand {staged['p50']:.3f} ({staged['p99']:.3f})")

        if "warp" in sections:
            folder = tempfile.mkdtemp(prefix="usv-bench-")
            seeds = list(range(1, args.seeds + 1))
            reference = lockstep_reference(bin_dir, args.source, seeds, folder)
            best = None
            for warp in (float(w) for w in args.warps.split(",")):
                say(f"time warp {warp:g}: {load()}")
                runs = {seed: stack_run(bin_dir, args.source, warp, seed, folder, args.rt_priority)
                        for seed in seeds}
                misses = sum(r["misses"] for r in runs.values())
                trips = sum(r["trips"] for r in runs.values())
                matches = same_outcomes(runs, reference, time_tolerance_s=5.0)
                recovered = sum(r["recovered"] for r in runs.values())
                say(f"  warp {warp:g}: {misses} misses, {trips} trips, {recovered}/{len(seeds)} "
                    f"recovered, outcomes as lockstep: {matches}; " +
                    ", ".join(f"seed {s}: {r['attempts']} att {r['time_s']:.1f} s "
                              f"(lockstep {reference[s]['attempts']} att "
                              f"{reference[s]['time_s']:.1f} s)" for s, r in runs.items()))
                for s, r in runs.items():
                    if r["misses"]:
                        say(f"  warp {warp:g}, seed {s}: deadline misses {r['by_service']}")
                # The issue's criterion: zero deadline misses and the lockstep runs' outcomes.
                # Gateway trips (a demand older than gateway.stale_after_s of stack time, at warp
                # F 1/F of that in wall time) are counted and shown, not judged.
                if misses == 0 and matches:
                    best = (warp, recovered, trips)
                else:
                    break
            shutil.rmtree(folder, ignore_errors=True)
            if best:
                warp, recovered, trips = best
                ref_recovered = sum(reference[s]["recovered"] for s in seeds)
                row(f"full DDS stack (SCHED_FIFO {args.rt_priority}), largest time warp with "
                    "0 deadline misses and the lockstep outcomes",
                    f"{warp:g}x ({recovered}/{len(seeds)} recovered, lockstep {ref_recovered}/"
                    f"{len(seeds)}; same attempts per seed, times within 5 s; {trips} gateway "
                    "trips, one per mission the startup trip before the first demand)", ">= 20x",
                    warp >= 20)
            else:
                row("full DDS stack, largest time warp with 0 deadline misses and the lockstep "
                    "outcomes",
                    "none of " + args.warps, ">= 20x", False)

        if "planner" in sections:
            planner = benchmark_json(os.path.join(bin_dir, "bench_planner"),
                                     "--benchmark_filter=BM_PlanningTimeOverTheGrid")
            p = next(iter(planner.values()))
            row("planner p99 (wall / CPU)", f"{p['wall_p99_ms']:.1f} / {p['cpu_p99_ms']:.1f} ms",
                "<= 50 ms", p["wall_p99_ms"] <= 50.0)

        if "recorder" in sections:
            recorder = os.path.join(bin_dir, "bench_recorder")
            built = subprocess.run(["cmake", "--build", args.build, "--target", "bench_recorder"],
                                   capture_output=True).returncode == 0
            if built and os.path.exists(recorder):
                rec, preamble = benchmark_run(recorder)
                stack = re.search(r"(\d+) messages/s, (\S+) kB/s\s+RECORDING SIZE: (\S+) MB per hour",
                                  preamble)
                if stack:
                    row("recorder, full stack run (synchronous, normal)",
                        f"{stack.group(1)} messages/s, {stack.group(2)} kB/s, "
                        f"{stack.group(3)} MB per hour of mission")
                rates = [f"{b['items_per_second']:.3g} ({name.split('/')[0]})"
                         for name, b in rec.items() if "items_per_second" in b]
                row("recorder sustained messages/s (wall)", " / ".join(rates) if rates else "n/a")
            else:
                row("recorder messages/s", "n/a")

        if "simgap" in sections:
            gap = benchmark_json(os.path.join(bin_dir, "bench_simgap"),
                                 "--benchmark_filter=BM_SimGap900sWavesAndDelay")
            g = next(iter(gap.values()))
            seconds = g["real_time"] if g["time_unit"] == "s" else g["real_time"] / 1e3
            row("sim-gap seconds for a 900 s log", f"{seconds:.2f} s", "<= 10 s", seconds <= 10.0)

    say(f"done: {load()}")
    width = max(len(r[0]) for r in rows)
    print()
    print(f"Performance ({os.cpu_count()} cores, {load()} at the end)")
    print(f"| {'figure'.ljust(width)} | value | target | |")
    print(f"|{'-' * (width + 2)}|---|---|---|")
    for figure, value, target, verdict in rows:
        print(f"| {figure.ljust(width)} | {value} | {target} | {verdict} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
