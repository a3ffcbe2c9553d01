#!/usr/bin/env python3
"""scripts/bench_report.py on made-up harness results: the cases where a table could say
more than was measured (an errored case, a run without OpenCV, repetitions, keypoints that
differ from cv::FAST's, results with nothing in them)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

REPORT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "bench_report.py")
FRAMES = [("astronaut", "512x512-own"), ("astronaut", "1920x1080"),
          ("graf1", "800x640-own"), ("graf1", "1920x1080")]


def case(kernel, photo, size, speedup, cv=True, identical=True, **extra):
    name = f"matrix/{kernel}/9_16/nms/{photo}/{size}/real_time"
    ms = 1.0 / speedup
    b = {"name": name, "run_name": name, "run_type": "iteration", "ms": ms, "MPix_s": 100 / ms,
         "keypoints": 1000}
    if cv:
        b.update(cv_ms=1.0, cv_MPix_s=100.0, identical=1 if identical else 0)
        if identical:
            b["speedup"] = speedup
    b.update(extra)
    return b


def matrix(avx2=4.0, avx512=6.0, **kw):
    return [case(k, p, s, v, **kw) for k, v in (("avx2", avx2), ("avx512", avx512))
            for p, s in FRAMES]


class Report(unittest.TestCase):
    def run_report(self, benchmarks, context=None, raw=None):
        with tempfile.TemporaryDirectory() as d:
            js, md = os.path.join(d, "r.json"), os.path.join(d, "r.md")
            with open(js, "w") as f:
                f.write(raw if raw is not None else
                        json.dumps({"context": context or {"opencv_version": "4.6.0"},
                                    "benchmarks": benchmarks}))
            with open(md, "w") as f:
                f.write("prose\n")
            p = subprocess.run([sys.executable, REPORT, js, "--markdown", md],
                               capture_output=True, text=True)
            with open(md) as f:
                return p.returncode, f.read(), p.stderr

    def bars_row(self, text, kernel):
        return next(l for l in text.splitlines() if l.startswith(f"| {kernel} |") and "vs" not in l
                    and l.count("|") == 6)

    def test_all_frames_measured(self):
        rc, text, _ = self.run_report(matrix())
        self.assertEqual(rc, 0)
        self.assertIn("| avx512 | 6.00x (6.00x) | - | - | 1.50 |", text)
        self.assertIn("Each cell is over the 4 frames", text)

    def test_an_errored_case_is_named_in_its_cell(self):
        rows = matrix()
        worst = case("avx2", "graf1", "1920x1080", 1.0)
        rows = [r for r in rows if r["name"] != worst["name"]]
        rows.append({"name": worst["name"], "run_name": worst["name"], "run_type": "iteration",
                     "error_occurred": True, "error_message": "out of memory"})
        rc, text, _ = self.run_report(rows)
        self.assertEqual(rc, 0)
        self.assertIn("1 of 4 frames failed (error)", self.bars_row(text, "avx2"))
        self.assertNotIn("failed", self.bars_row(text, "avx512"))

    def test_a_mismatch_is_left_out_of_speed_vs_avx2(self):
        rows = matrix()
        # avx512 differs from cv::FAST on one frame, where it would be 100x faster than avx2
        rows[-1] = case("avx512", *FRAMES[-1], 400.0, identical=False)
        rc, text, _ = self.run_report(rows)
        self.assertEqual(rc, 0)
        row = self.bars_row(text, "avx512")
        self.assertIn("1 of 4 frames differ from cv::FAST", row)
        self.assertTrue(row.endswith("| 1.50 |"), row)

    def test_an_errored_case_repeated_counts_once(self):
        name = "matrix/avx2/9_16/nms/graf1/1920x1080/real_time"
        rows = [r for r in matrix() if r["name"] != name]
        rows += [{"name": name, "run_name": name, "run_type": "iteration", "error_occurred": True,
                  "error_message": "out of memory"}] * 3
        rc, text, _ = self.run_report(rows)
        self.assertEqual(rc, 0)
        self.assertIn("1 of 4 frames failed (error)", self.bars_row(text, "avx2"))
        self.assertIn("1 case(s) reported an error", text)

    def test_without_opencv_no_bar_is_computed(self):
        # a headline case and a threads case without cv::FAST or the yardstick: their cells
        # say "-", never "-x"
        extra = [{"name": "headline/astronaut/512x512-own", "run_type": "iteration", "ms": 0.1,
                  "MPix_s": 2600.0, "keypoints": 1000, "x_floor": 20.0},
                 {"name": "threads/astronaut/1920x1080", "run_type": "iteration", "ms_1t": 0.2,
                  "ms_2t": 0.1, "speedup": 2.0, "identical": 1, "keypoints": 1000}]
        rc, text, _ = self.run_report(matrix(cv=False) + extra,
                                      {"opencv_version": "not built with OpenCV"})
        self.assertEqual(rc, 0)
        self.assertIn("No cv::FAST in this run", text)
        self.assertIn("| astronaut | 512x512 (own) |", text)
        self.assertIn("| astronaut | 1920x1080 |", text)
        self.assertNotIn("frames differ from cv::FAST", text)
        self.assertNotIn("-x", text)

    def test_repetitions_count_each_case_once(self):
        rows = []
        for b in matrix():
            rows += [dict(b, speedup=b["speedup"] * 0.5), dict(b, speedup=b["speedup"] * 2)]
            rows.append(dict(b, name=b["name"] + "_median", run_type="aggregate",
                             aggregate_name="median"))
        rc, text, _ = self.run_report(rows)
        self.assertEqual(rc, 0)
        self.assertIn("| avx512 | 6.00x (6.00x) | - | - | 1.50 |", text)
        self.assertIn("Each cell is over the 4 frames", text)

    def test_empty_or_unreadable_results_leave_the_markdown(self):
        for raw in ("", "{}", json.dumps({"benchmarks": []})):
            rc, text, err = self.run_report([], raw=raw)
            self.assertNotEqual(rc, 0, raw)
            self.assertEqual(text, "prose\n", raw)
            self.assertIn("left as it was", err)


if __name__ == "__main__":
    unittest.main()
