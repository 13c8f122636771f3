#!/usr/bin/python3
"""Unit tests of bench/results/write_results.py on small synthetic captures with known numbers: each
section's table row, the derived numbers (ratios, rates) and the goals' met / not met computed from them,
and the sections of missing captures. Standard library only (unittest).

    write_results_test.py [REPO]
"""
import importlib.util
import json
import os
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def load_module(root):
    spec = importlib.util.spec_from_file_location("write_results",
                                                  os.path.join(root, "bench", "results", "write_results.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


wr = None


def gbench(rows):
    """A Google Benchmark JSON (--benchmark_out_format=json) with the given (name, cpu_time, unit) rows."""
    return {"context": {"num_cpus": 2},
            "benchmarks": [{"name": n, "run_name": n, "run_type": "iteration", "iterations": 100, "real_time": t,
                            "cpu_time": t, "time_unit": u} for n, t, u in rows]}


class WriteResultsTest(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.TemporaryDirectory()
        self.dir = self.work.name

    def tearDown(self):
        self.work.cleanup()

    def write(self, name, content):
        with open(os.path.join(self.dir, name), "w") as f:
            f.write(content if isinstance(content, str) else json.dumps(content))

    def page(self):
        return wr.render(self.dir)

    def test_number_format(self):
        self.assertEqual(wr.num(2.9134888355305716e-17, 2), "2.9·10⁻¹⁷")
        self.assertEqual(wr.num(96358124.7078022), "9.64·10⁷")
        self.assertEqual(wr.num(-127.7352725991264), "−128")
        self.assertEqual(wr.seconds(4.4e-5), "44 µs")
        self.assertEqual(wr.seconds(0.0761), "76.1 ms")

    def test_riccati_rows(self):
        self.write("bench_riccati.json", gbench([("BM_care/4", 44.0, "us"), ("BM_care/60", 76100.0, "us"),
                                                 ("BM_dare/4", 52.4, "us"), ("BM_dare/60", 63.0, "ms")]))
        page = self.page()
        self.assertIn("| 4 | 44 µs | 52.4 µs |", page)
        self.assertIn("| 60 | 76.1 ms | 63 ms |", page)

    def test_lambert_ratio_is_computed(self):
        self.write("lambert_compare_scipy.json", {"unit": "us per solve",
                                                  "srpctl": {"vallado_7_5": 0.5, "random_single_revolution": 0.64},
                                                  "scipy": {"vallado_7_5": 50.0, "random_single_revolution": 51.2}})
        page = self.page()
        self.assertIn("| Vallado 7-5 | 500 ns | 50 µs | 100× |", page)
        self.assertIn("| random single-revolution | 640 ns | 51.2 µs | 80× |", page)

    def test_force_model_rows(self):
        def median(name, cpu_ns, **counters):
            row = {"name": name + "_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
                   "repetitions": 5, "iterations": 5, "real_time": cpu_ns, "cpu_time": cpu_ns, "time_unit": "ns"}
            row.update(counters)
            return row
        self.write("force_model_bench.json", {"context": {}, "benchmarks": [
            median("acceleration/none", 150.0), median("truth_step_1s/none", 2000.0, evals=7.0),
            median("acceleration/all", 5000.0), median("truth_step_1s/all", 40000.0, evals=7.01),
            median("part/rotation_N_to_F", 550.0),
            median("correction/j2", 3.5e7, iterations=3.0, propagations=22.0, open_loop_miss_m=16009.7,
                   miss_m=1.3e-9)]})
        page = self.page()
        self.assertIn("| none (two-body) | 150 ns | 2 µs | 7 | 1× |", page)
        self.assertIn("| all: `field,drag,sun,moon,srp` | 5 µs | 40 µs | 7.01 | 20× |", page)
        self.assertIn("| `rotation_N_to_F` (precession, nutation, GAST): j2, zonal, field | 550 ns |", page)
        self.assertIn("| `j2` | 35 ms | 3 | 22 | 16 km | 1.3·10⁻⁹ m |", page)

    def test_montecarlo_goal(self):
        self.write("montecarlo_bench.json", {
            "runs": 400, "methods": ["lqr", "observer-lqr", "observer-lqr-dob"], "cpus": 2,
            "runs_csv_identical_across_jobs": True,
            "campaigns": [{"jobs": 1, "wall_s": [4.0, 3.2, 3.3], "cpu_s": [3.1, 3.0, 3.05], "load_average_1min": 1.0},
                          {"jobs": 2, "wall_s": [5.0, 6.0, 5.5], "cpu_s": [6.0, 6.1, 6.2], "load_average_1min": 2.5}]})
        page = self.page()
        self.assertIn("| 1 | 3 | 3.2 s | 125 | 375 | 3 s | 133 | 1.00 |  |", page)
        self.assertIn("| 2 | 3 | 5 s | 80 | 240 | 6 s | 66.7 | 2.50 | ≥ 100 runs/s: **not met** |", page)

    def test_gaingen_octave_goal(self):
        self.write("gaingen_compare_octave.txt", "\n".join([
            "=== gaingen vs Octave, paper mission, whole process, 11 interleaved runs (wall time: min / median / max)",
            "gaingen design (hinf: c2d, lqr, dlqr, place, H-inf bisection x2, q31, emit)     24.0 /    25.0 /    40.0 ms",
            "octave-cli bench/gaingen/paper_design.m (same design, no emission)            270.0 /   300.0 /   380.0 ms",
            "ratio octave / gaingen: of the medians 12.0, of the minima 11.2 (goal: at least 10)",
            "gaingen design missions/paper.toml (lqr, no H-inf)                              10.0 /    11.0 /    12.0 ms",
            "octave: gamma_min continuous 1.0000007 discrete 1.04043", ""]))
        page = self.page()
        self.assertIn("| of the medians | 12× | ≥ 10×: **met** |", page)
        self.assertIn("| of the minima | 11.2× |  |", page)
        self.assertIn("continuous 1.0000007, discrete 1.04043", page)

    def test_firmware_goals(self):
        row = "%-8s %10d %9d %8d B %8d B %6d B %8d B %6d B  %s"
        self.write("firmware_count_instructions.txt", "\n".join([
            "arithmetic instr/step   in step  step code    (check)   tables controller    stack  libraries",
            row % ("float", 314, 293, 1918, 0, 400, 84, 88, "-"),
            row % ("q31", 309, 301, 1636, 0, 400, 84, 104, "-"),
            row % ("float_os", 276, 252, 1610, 172, 400, 84, 88, "-"),
            row % ("q31_os", 361, 343, 1630, 572, 400, 84, 144, "memcpy"),
            "lower bound of the paper loop: 64 multiply-accumulates + 64 coefficient loads per step (controller.hpp)",
            "host (x86-64), valgrind --tool=callgrind, instructions per step:",
            "  float         295", "  q31           485", ""]))
        page = self.page()
        self.assertIn("| float -O3 | 314 | 293 | 1918 B | 400 B | 2318 B | 84 + 88 = 172 B | 0 B | — | "
                      "instructions met; flash **not met**; RAM met |", page)
        self.assertIn("| q31 -O3 | 309 | 301 | 1636 B | 400 B | 2036 B | 84 + 104 = 188 B | 0 B | — | "
                      "instructions **not met**; flash met; RAM met |", page)
        self.assertIn("- float: all three goals in one build: **met** (float -Os).", page)
        self.assertIn("- q31: all three goals in one build: **not met**.", page)
        self.assertIn("instructions per step: float 295, q31 485.", page)

    def test_fixed_point(self):
        self.write("leo-q31-run-metrics.json", json.dumps({"observer-lqr-dob": {"fixed_point": {
            "max_command_difference_m_s2": 2e-6, "max_command_difference_of_limit": 0.002, "ranges_hold": False,
            "same_input": {"max_command_difference_m_s2": 1e-9, "max_command_difference_of_limit": 1e-6},
            "firmware_range": {"range_exceeded_steps": 3},
            "signals": [{"max_abs": 3.0, "declared": 4.0, "samples_at_limit": 0},
                        {"max_abs": 5.0, "declared": 4.0, "samples_at_limit": 7}]}}}))
        page = self.page()
        self.assertIn("| leo-cubesat | `observer-lqr-dob` | 2.00·10⁻⁶ m/s² (0.2 % of the limit) | "
                      "1.00·10⁻⁹ m/s² (1.0·10⁻⁴ % of the limit) | 125 % | 7 | 3 | **no** |", page)

    def test_soak(self):
        kinds = ("corrupt", "truncate", "oversize", "duplicate", "reorder", "drop", "garbage")
        self.write("soak.json", {
            "mission": "leo-cubesat", "hours": 24.0, "samples": 86401, "arith": "double", "method": "observer-lqr-dob",
            "link_faults": "seed=7,drop=0.01", "timeout_ms": 20, "attempts": 10, "identical": True,
            "injected": {"tx": {k: i + 1 for i, k in enumerate(kinds)}, "rx": {k: 10 for k in kinds}},
            "injected_total": 98, "detected_damaged_frames": {"tx": 6, "rx": 30}, "survived": 98,
            "host": {"lost_samples": 0, "retries": 12, "timeouts": 11}, "firmware": {"steps": 86401},
            "memory": {"hostsim_rss_start_kib": 7168, "hostsim_rss_end_kib": 26624, "hostsim_trace_kib": 19575,
                       "hostsim_peak_rss_kib": 122880, "peer_rss_start_kib": 1056, "peer_rss_end_kib": 1056,
                       "peer_hwm_kib": 1056, "sil_peak_rss_kib": 30720, "rss_samples": 1740},
            "hil_wall_s": 199.7, "sil_wall_s": 3.3, "checks_failed": []})
        page = self.page()
        self.assertIn("(in `make soak`)", page)
        self.assertIn("| 86401 | bit for bit | 98 | 98 | 0 | 12 (11) | 86401 | all passed |", page)
        self.assertIn("| tx | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 6 |", page)
        self.assertIn("| hostsim hil | 7 MiB | 26 MiB | 19 MiB (its trace: 19.1 MiB) | 120 MiB |", page)
        self.assertIn("| peer (firmware) | 1.03 MiB | 1.03 MiB | 0 KiB | 1.03 MiB |", page)
        self.assertIn("Wall time: 3 m 20 s for the HIL flight", page)

    def test_forces_comparison_and_the_readme_blocks(self):
        def run(miss, lambert, iterations):
            return {"truth": {"guidance": {"lambert_open_loop_miss_m": lambert, "reference_miss_m": 4e-9,
                                           "iterations": iterations, "correction_m_s": 9.6}},
                    "lqr": {"terminal_error_m": miss, "rms_error_m": 2.0, "control_energy": 1e-5,
                            "landing_miss_m": miss, "firmware": {"saturated_steps": 0}}}
        self.write("orbit-raise-full-metrics.json", run(2.5e-5, 13027.0, 3))
        self.write("orbit-raise-kepler-metrics.json", run(12670.0, 13027.0, 0))
        self.write("orbit-raise-srp-metrics.json", run(2.05e-5, 0.208, 1))
        page = self.page()
        self.assertIn("misses the target by 13027 m; the reference followed misses by 4.0·10⁻⁹ m (3 corrections", page)
        self.assertIn("| `lqr` | 12670 m | 2 m | 1.00·10⁻⁵ m²/s³ | 12670 m | 0 |", page)
        readme = ("# x\n\n<!-- generated by bench/results/write_results.py: forces -->\nstale\n<!-- end of forces -->\n"
                  "kept\n")
        out = wr.render_readme(self.dir, readme)
        self.assertIn("| `lqr` | 2.50·10⁻⁵ m | 12670 m | 2.05·10⁻⁵ m |", out)
        self.assertNotIn("stale", out)
        self.assertTrue(out.endswith("<!-- end of forces -->\nkept\n"), out)
        self.assertEqual(wr.render_readme(self.dir, out), out)  # regenerating changes nothing

    def test_reference_arc_counts(self):
        self.write("arc_count_instructions_m4f.txt", "scalar     instr/sample\ndouble            33607\nfloat  533\n")
        page = self.page()
        self.assertIn("| Cortex-M4F (software double) | 33607 | 533 |", page)
        self.assertIn("No capture: no `arc_count_instructions_m7.txt`", page)
        self.write("arc_count_instructions_m7.txt", "scalar     instr/sample\ndouble 891\nfloat 521\n")
        readme = "<!-- generated by bench/results/write_results.py: reference-arc -->\n<!-- end of reference-arc -->\n"
        self.assertIn("| Cortex-M7 (hardware double) | 891 | 521 |", wr.render_readme(self.dir, readme))

    def test_lambert_counts(self):
        self.write("lambert_count_instructions_m4f.txt",
                   "problem         instr/solve  flash bytes\nleo-cubesat          212345        9876\n")
        page = self.page()
        self.assertIn("## Lambert onboard: instructions per solve", page)
        self.assertIn("| Cortex-M4F (software double) | 212345 | 9876 |", page)
        self.assertIn("No capture: no `lambert_count_instructions_m7.txt`", page)
        readme = "<!-- generated by bench/results/write_results.py: lambert -->\n<!-- end of lambert -->\n"
        self.assertIn("No capture: no `lambert_count_instructions_m7.txt`", wr.render_readme(self.dir, readme))
        self.write("lambert_count_instructions_m7.txt", "problem instr/solve flash bytes\nleo-cubesat 4321 3456\n")
        out = wr.render_readme(self.dir, readme)
        self.assertIn("| Cortex-M4F (software double) | 212345 | 9876 |", out)
        self.assertIn("| Cortex-M7 (hardware double) | 4321 | 3456 |", out)
        self.assertEqual(wr.render_readme(self.dir, out), out)  # regenerating changes nothing

    def test_provenance_of_a_capture_taken_again(self):
        self.write("header.json", {"date_utc": "2026-12-17 10:25", "commit": "aaaaaaa", "uncommitted_changes": 0,
                                   "nproc": 2, "cpu_model": "x", "load_average": [0.1, 0.2, 0.3]})
        self.write("leo-q31-run-metrics.json", {})
        self.write("provenance.json", {"leo-q31-run-metrics.json": {"commit": "bbbbbbb", "uncommitted_changes": 2,
                                                                     "date_utc": "2026-12-17 13:00"},
                                       "paper-q31-run-metrics.json": {"commit": "aaaaaaa", "uncommitted_changes": 0,
                                                                      "date_utc": "2026-12-17 10:30"}})
        self.write("paper-q31-run-metrics.json", {})
        page = self.page()
        shown = self.dir.rstrip("/")
        self.assertIn("capture: `%s/leo-q31-run-metrics.json`, taken again 2026-12-17 13:00 UTC at commit `bbbbbbb` "
                      "(working tree 2 uncommitted changes)." % shown, page)
        self.assertIn("capture: `%s/paper-q31-run-metrics.json`." % shown, page)  # the header's commit: not repeated

    def test_make_test_log(self):
        self.write("make-test.log", "\n".join([
            "=== host-sanitize", "100% tests passed, 0 tests failed out of 549", "=== cortex-m4f",
            "98% tests passed, 1 tests failed out of 63", "=== cross-target arithmetic digests", "arithmetic.txt",
            "  host-sanitize    arithmetic digest 89798de61b4bf957 values 40800",
            "  cortex-m4f       arithmetic digest 89798de61b4bf957 values 40800",
            "compare-digests: 1 digests identical on 2 targets", "make test: wall 857 s", ""]))
        self.write("make-gains.log", "make gains: start at commit abc1234, ccache holding 0 files\n[53/53] Linking\n"
                   "make gains: wall 75 s\n")
        self.write("make-demo.log", "make demo: start at commit abc1234, ccache holding 3087 files\n")
        page = self.page()
        self.write("make-test-cold.log", "make test: start at commit abc1234, ccache holding 0 files\n"
                   "make test: wall 960 s\n")
        page = self.page()
        shown = self.dir.rstrip("/")
        self.assertIn("| `make gains` | `%s/make-gains.log` | `abc1234` | 0 | 1 m 15 s |  |" % shown, page)
        self.assertIn("| `make demo` | `%s/make-demo.log` | `abc1234` | 3087 | not in the log (the run failed?) |  |"
                      % shown, page)
        self.assertIn("| `make test` | `%s/make-test-cold.log` | `abc1234` | 0 | 16 m 00 s | ≤ 15 m 00 s: **not met** |"
                      % shown, page)
        self.assertIn("| `make test` | `%s/make-test.log` | `?` | ? | 14 m 17 s | ≤ 15 m 00 s: **met** |" % shown, page)
        self.assertIn("| host-sanitize | 549 | 0 | 549 |", page)
        self.assertIn("| cortex-m4f | 62 | 1 | 63 |", page)
        self.assertIn("| `arithmetic.txt` | arithmetic | `89798de61b4bf957` | 40800 | host-sanitize, cortex-m4f | "
                      "identical |", page)

    def test_missing_captures(self):
        page = self.page()
        self.assertTrue(page.startswith("# Results\n\nGenerated by bench/results/write_results.py from "
                                        "bench/results/captured/ (make bench) — do not edit."))
        self.assertIn("No capture: no `bench_riccati.json` in `%s/` (run `make bench`)." % self.dir, page)
        self.assertIn("No capture: no `soak.json` in `%s/` (run `make soak`)." % self.dir, page)
        self.assertIn("No capture: no `make-test.log` in `%s/` (the output of a `make test` run" % self.dir, page)


if __name__ == "__main__":
    wr = load_module(sys.argv.pop(1) if len(sys.argv) > 1 else ROOT)
    unittest.main()
