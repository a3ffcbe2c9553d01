#!/usr/bin/env python3
"""bench_report.py: Google Benchmark JSON from fastcorner_bench -> Markdown tables + SVG plot.

Usage: bench_report.py RESULTS.json --markdown docs/benchmarks.md [--svg docs/benchmarks.svg]
                       [--command "scripts/bench.sh"] [--note "..."] [--per-frame]

The Markdown file keeps its hand-written prose: only the part between the lines
"<!-- results:begin -->" and "<!-- results:end -->" is replaced (the file is created with
just that part if it does not exist). The SVG is written by hand here (no matplotlib): one
group of bars per photograph, MPix/s of every kernel measured and of cv::FAST beside them.
Ratios are taken from the harness, never recomputed: it reports a speed-up over OpenCV only
where the keypoints were identical, and a mismatch otherwise.
"""
import argparse
import html
import json
import math
import os
import re
import subprocess
import sys

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"


def lscpu():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return {}
    info = {}
    for line in out.splitlines():
        key, _, value = line.partition(":")
        info[key.strip()] = value.strip()
    return info


def size_key(size):
    """Sort 640x480 < 1920x1080 < 3840x2160, the photograph's own size first."""
    m = re.match(r"(\d+)x(\d+)", size)
    own = size.endswith("-own")
    return (0 if own else 1, int(m.group(1)) * int(m.group(2)) if m else 0)


def parse(results):
    """One row per case. With --benchmark_repetitions a case has several iteration rows and
    a median aggregate: the median stands for the case (its counters are the medians of the
    repetitions' counters), so no case counts twice in a table or a mean."""
    iterations, medians = {}, {}
    for b in results.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        name = re.sub(r"/real_time$", "", b.get("run_name", b["name"]))
        if b.get("run_type", "iteration") == "iteration":
            iterations.setdefault(name, []).append(b)
        elif b.get("aggregate_name") == "median":
            medians[name] = b
    rows = []
    for name, runs in iterations.items():
        if len(runs) > 1 and name not in medians:
            print(f"bench_report.py: {name} ran {len(runs)} times without a median aggregate; "
                  "the first run stands for it", file=sys.stderr)
        b = medians[name] if len(runs) > 1 and name in medians else runs[0]
        rows.append(dict(b, name=name, parts=name.split("/")))
    return rows


def errored(results):
    """The cases that reported an error, each once however many repetitions reported it: no
    row of theirs is in any table or mean."""
    cases = {}
    for b in results.get("benchmarks", []):
        if b.get("error_occurred"):
            name = re.sub(r"/real_time$", "", b.get("run_name", b["name"]))
            cases.setdefault(name, b.get("error_message", ""))
    return list(cases.items())


def fmt(value, digits=2):
    if value is None:
        return "-"
    if value >= 100:
        return f"{value:,.0f}"
    return f"{value:.{digits}f}"


def down(value, digits=2):
    """A ratio to `digits` decimals, rounded down, where it is read against a bar: a
    speed-up of 1.797 against 1.8 prints as 1.79, not as 1.80."""
    scale = 10 ** digits
    return f"{math.floor(value * scale + 1e-9) / scale:.{digits}f}"


def times(value, digits=1):
    """A multiple such as 12.3x, or "-" where nothing was measured."""
    return "-" if value is None else f"{fmt(value, digits)}x"


def ratio_cell(row):
    if "cv_ms" not in row:
        return "-"
    if row.get("identical") != 1:
        return "**mismatch** (no ratio)"
    return f"{down(row['speedup'])}x"


def headline_table(rows):
    lines = [
        "| photograph | size | keypoints | fastcorner ms | fastcorner MPix/s | cv::FAST ms | "
        "cv::FAST MPix/s | speed-up | fastcorner / floor | cv::FAST / floor |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in sorted(rows, key=lambda r: (r["parts"][1], size_key(r["parts"][2]))):
        lines.append(
            f"| {r['parts'][1]} | {r['parts'][2].replace('-own', ' (own)')} | "
            f"{r['keypoints']:.0f} | {fmt(r['ms'], 3)} | {fmt(r['MPix_s'])} | "
            f"{fmt(r.get('cv_ms'), 3)} | {fmt(r.get('cv_MPix_s'))} | {ratio_cell(r)} | "
            f"{fmt(r['x_floor'], 1)}x | {times(r.get('cv_x_floor'))} |"
        )
    return lines


def thread_table(rows):
    lines = [
        "| photograph | size | keypoints | 1 thread ms | 2 threads ms | speed-up | "
        "yardstick: 2 std::threads per frame, ms | yardstick speed-up | output identical |",
        "|---|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in sorted(rows, key=lambda r: (r["parts"][1], size_key(r["parts"][2]))):
        lines.append(
            f"| {r['parts'][1]} | {r['parts'][2]} | {r['keypoints']:.0f} | {fmt(r['ms_1t'], 3)} | "
            f"{fmt(r.get('ms_2t'), 3)} | {down(r['speedup'])}x | {fmt(r.get('ms_spawned'), 3)} | "
            f"{times(r.get('speedup_spawned'), 2)} | {'yes' if r.get('identical') == 1 else '**no**'} |"
        )
    speedups = [r["speedup"] for r in rows if "speedup" in r and r.get("identical") == 1]
    differ = sum(1 for r in rows if r.get("identical") != 1)
    if speedups:
        lines += ["", f"Two threads against one: geomean {down(geomean(speedups))}x, lowest "
                  f"{down(min(speedups))}x; {sum(v >= 1.8 for v in speedups)} of {len(speedups)} "
                  f"frames at 1.8x or more (from the unrounded ratios)"
                  + (f"; {differ} frame(s) whose outputs differ left out." if differ else ".")]
    return lines


def kernels_in_order(rows):
    """The kernels of matrix rows, each once, in the harness's (registry priority) order."""
    kernels = []
    for r in rows:
        if r["parts"][1] not in kernels:
            kernels.append(r["parts"][1])
    return kernels


def kernel_groups(matrix):
    """{photo: {series: MPix/s}} from matrix rows, cv::FAST as the median of its samples."""
    groups = {}
    cv = {}
    for r in matrix:
        kernel, photo = r["parts"][1], r["parts"][4]
        groups.setdefault(photo, {})[kernel] = r["MPix_s"]
        if "cv_MPix_s" in r:
            cv.setdefault(photo, []).append(r["cv_MPix_s"])
    for photo, values in cv.items():
        values.sort()
        groups[photo]["cv::FAST"] = values[len(values) // 2]
    return groups


def kernel_table(matrix, size):
    groups = kernel_groups(matrix)
    photos = sorted(groups)
    series = kernels_in_order(matrix) + ["cv::FAST"]  # OpenCV last
    mismatched = {(r["parts"][1], r["parts"][4]) for r in matrix if "cv_ms" in r and r.get("identical") != 1}
    lines = [f"MPix/s at {size}, 9_16, t=20, strict NMS, one thread "
             "(* = keypoints differ from cv::FAST's):", "",
             "| kernel | " + " | ".join(photos) + " |",
             "|---|" + "---:|" * len(photos)]
    for s in series:
        cells = []
        for p in photos:
            v = groups[p].get(s)
            cells.append(fmt(v) + ("*" if (s, p) in mismatched else "") if v is not None else "-")
        lines.append(f"| {s} | " + " | ".join(cells) + " |")
    return lines


def per_frame_table(matrix):
    """9_16 speed-up over cv::FAST of every kernel measured, one row per frame (--per-frame)."""
    rows = [r for r in matrix if r["parts"][2] == "9_16" and r["parts"][3] == "nms"]
    kernels = kernels_in_order(rows)
    frames = sorted({(r["parts"][4], r["parts"][5]) for r in rows}, key=lambda f: (f[0], size_key(f[1])))
    cell = {(r["parts"][1], r["parts"][4], r["parts"][5]): r for r in rows}
    lines = ["| photograph | size | keypoints | cv::FAST ms | " +
             " | ".join(f"{k} ms | {k} x" for k in kernels) + " |",
             "|---|---|---:|---:|" + "---:|---:|" * len(kernels)]
    for photo, size in frames:
        some = next(cell[(k, photo, size)] for k in kernels if (k, photo, size) in cell)
        cells = []
        for k in kernels:
            r = cell.get((k, photo, size))
            cells += [fmt(r["ms"], 3), ratio_cell(r)] if r else ["-", "-"]
        lines.append(f"| {photo} | {size.replace('-own', ' (own)')} | {some['keypoints']:.0f} | "
                     f"{fmt(some.get('cv_ms'), 3)} | " + " | ".join(cells) + " |")
    return lines


def baseline_table(rows):
    lines = [
        "| photograph | size | sse2 ms | cv::FAST (setUseOptimized(false)) ms | speed-up |",
        "|---|---|---:|---:|---:|",
    ]
    for r in sorted(rows, key=lambda r: (r["parts"][2], size_key(r["parts"][3]))):
        lines.append(f"| {r['parts'][2]} | {r['parts'][3]} | {fmt(r['ms'], 3)} | "
                     f"{fmt(r.get('cv_ms'), 3)} | {ratio_cell(r)} |")
    return lines


def geomean(values):
    values = [v for v in values if v and v > 0]
    if not values:
        return None
    product = 1.0
    for v in values:
        product *= v
    return product ** (1.0 / len(values))


def bars_table(matrix, baseline, failed_names=()):
    """The issues' speed bars from this run: photographs at their own size and 1920x1080.
    A cell counts its frames against every frame of the run: a case that reported an error
    (failed_names) or whose keypoints differ from cv::FAST's is named in the cell, since
    leaving the worst frame out would flatter the bar."""
    frames = lambda size: size.endswith("-own") or size == "1920x1080"
    rows = [r for r in matrix if frames(r["parts"][5]) and r["parts"][3] == "nms"]
    if not any("cv_ms" in r for r in rows):
        return ["No cv::FAST in this run (the harness was built without OpenCV): the issues' "
                "bars are ratios to it, so none is computed."]
    kernels = kernels_in_order(rows)
    failed = [n.split("/") for n in failed_names if n.startswith("matrix/")]
    failed = [p for p in failed if len(p) == 6 and frames(p[5]) and p[3] == "nms"]
    all_frames = {(r["parts"][4], r["parts"][5]) for r in rows} | {(p[4], p[5]) for p in failed}
    # Against avx2 through cv::FAST: each case pairs its kernel with cv::FAST in the same
    # iterations, while two kernels' cases run minutes apart, when a shared machine may be
    # slower or faster. The ratio of their speed-ups cancels that; a frame where either has
    # none (keypoints differ) is left out, as in the geomean beside it.
    key = lambda r: (r["parts"][1], r["parts"][2], r["parts"][4], r["parts"][5])
    speedup = {key(r): r["speedup"] for r in rows if "speedup" in r}

    def vs_avx2_of(k):
        return [v / speedup[("avx2", pat, ph, sz)] for (kk, pat, ph, sz), v in speedup.items()
                if kk == k and pat == "9_16" and ("avx2", pat, ph, sz) in speedup]

    lines = ["| kernel | 9_16 vs cv::FAST: geomean (worst) | 7_12 vs cv::FAST, times only | "
             "5_8 vs cv::FAST, times only | 9_16 speed vs avx2 |",
             "|---|---:|---:|---:|---:|"]
    for k in kernels:
        cells = []
        for pattern, key in (("9_16", "speedup"), ("7_12", "time_ratio"), ("5_8", "time_ratio")):
            cases = [r for r in rows if r["parts"][1] == k and r["parts"][2] == pattern]
            values = [r[key] for r in cases if key in r]
            g = geomean(values)
            cell = f"{down(g)}x ({down(min(values))}x)" if g else "-"
            # 9_16's speed-up exists only where the keypoints equal cv::FAST's: a frame that
            # differs is left out of the geomean, and said so here
            if key == "speedup" and len(values) < len(cases):
                cell += f", **{len(cases) - len(values)} of {len(all_frames)} frames differ from cv::FAST**"
            errors = sum(1 for p in failed if p[1] == k and p[2] == pattern)
            if errors and (values or cases):
                cell += f", **{errors} of {len(all_frames)} frames failed (error)**"
            cells.append(cell)
        g = geomean(vs_avx2_of(k))
        cells.append(down(g) if g else "-")
        lines.append(f"| {k} | " + " | ".join(cells) + " |")
    n_frames = len(all_frames)
    lines += ["", f"Each cell is over the {n_frames} frames (unless it says that some are left "
              "out): the photographs at their own size and at 1920x1080; ratios are rounded down."]
    base_cases = [r for r in baseline if frames(r["parts"][3])]
    base = [r["speedup"] for r in base_cases if "speedup" in r]
    if base:
        differ = len(base_cases) - len(base)
        lines += ["", f"sse2 vs cv::FAST's SSE2 path (setUseOptimized(false)), 9_16: geomean "
                  f"{down(geomean(base))}x, worst {down(min(base))}x over {len(base)} frames"
                  + (f" (**{differ} more differ from cv::FAST**)." if differ else ".")]
    return lines


def pairs_table(pairs):
    """Kernel against kernel (pairs/ cases), photographs at their own size and 1920x1080."""
    frames = lambda size: size.endswith("-own") or size == "1920x1080"
    rows = [r for r in pairs if frames(r["parts"][4]) and "vs_twin" in r]
    lines = ["| kernel | against | speed ratio: geomean (slowest frame, fastest frame) | frames |",
             "|---|---|---:|---:|"]
    order = []
    for r in rows:
        if (r["parts"][1], r["parts"][2]) not in order:
            order.append((r["parts"][1], r["parts"][2]))
    for kernel, twin in order:
        values = [r["vs_twin"] for r in rows if (r["parts"][1], r["parts"][2]) == (kernel, twin)]
        lines.append(f"| {kernel} | {twin} | {down(geomean(values))} ({down(min(values))}, "
                     f"{down(max(values))}) | {len(values)} |")
    return lines


PALETTE = ["#1b6ca8", "#e07b00", "#2e8b57", "#b03060", "#6a5acd", "#8b6914", "#008b8b",
           "#cd5c5c", "#4682b4", "#9acd32", "#d2691e", "#708090", "#ff1493", "#556b2f"]
OPENCV_COLOUR = "#444444"


def svg_plot(groups, title, subtitle):
    """Horizontal grouped bars: one group per photograph, one bar per series."""
    series = []
    for values in groups.values():
        for s in values:
            if s not in series and s != "cv::FAST":
                series.append(s)
    if any("cv::FAST" in v for v in groups.values()):
        series.append("cv::FAST")
    colour = {s: (OPENCV_COLOUR if s == "cv::FAST" else PALETTE[i % len(PALETTE)]) for i, s in enumerate(series)}
    vmax = max((v for values in groups.values() for v in values.values()), default=1.0)
    step = 10 ** len(str(int(vmax))) / 10
    while vmax / step > 8:
        step *= 2
    axis_max = step * (int(vmax / step) + 1)
    bar, gap, left, plot_w = 11, 14, 130, 640
    legend_h = 20 * ((len(series) + 4) // 5)
    top = 60 + legend_h
    height = top + sum(len(v) * bar + gap for v in groups.values()) + 40
    width = left + plot_w + 80
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>',
           f'<text x="{left}" y="20" font-size="14" font-weight="bold">{html.escape(title)}</text>',
           f'<text x="{left}" y="38" fill="#555">{html.escape(subtitle)}</text>']
    for i, s in enumerate(series):
        x, y = left + (i % 5) * 130, 52 + (i // 5) * 20
        out.append(f'<rect x="{x}" y="{y}" width="12" height="12" fill="{colour[s]}"/>')
        out.append(f'<text x="{x + 16}" y="{y + 10}">{html.escape(s)}</text>')
    y = top
    plot_bottom = height - 40
    tick = 0.0
    while tick <= axis_max + 1e-9:
        x = left + plot_w * tick / axis_max
        out.append(f'<line x1="{x:.1f}" y1="{top - 4}" x2="{x:.1f}" y2="{plot_bottom}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{plot_bottom + 14}" text-anchor="middle">{tick:,.0f}</text>')
        tick += step
    out.append(f'<text x="{left + plot_w / 2}" y="{plot_bottom + 30}" text-anchor="middle">'
               'MPix/s (higher is faster)</text>')
    for photo in sorted(groups):
        values = groups[photo]
        n = len(values)
        out.append(f'<text x="{left - 8}" y="{y + n * bar / 2 + 4:.1f}" text-anchor="end" '
                   f'font-weight="bold">{html.escape(photo)}</text>')
        for s in series:
            if s not in values:
                continue
            w = plot_w * values[s] / axis_max
            out.append(f'<rect x="{left}" y="{y}" width="{w:.1f}" height="{bar - 2}" fill="{colour[s]}">'
                       f'<title>{html.escape(s)}: {values[s]:.0f} MPix/s</title></rect>')
            out.append(f'<text x="{left + w + 3:.1f}" y="{y + bar - 3}" font-size="9">{values[s]:,.0f}</text>')
            y += bar
        y += gap
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("json")
    ap.add_argument("--markdown", required=True)
    ap.add_argument("--svg", help="the plot (none without it)")
    ap.add_argument("--command", default="scripts/bench.sh")
    ap.add_argument("--note", default="")
    ap.add_argument("--per-frame", action="store_true",
                    help="one table of every kernel's 9_16 speed-up per frame, instead of one "
                         "table of MPix/s per frame size")
    args = ap.parse_args()
    try:
        with open(args.json) as f:
            results = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"bench_report.py: cannot read {args.json}: {e}; {args.markdown} left as it was")
    rows = parse(results)
    if not rows:
        sys.exit(f"bench_report.py: {args.json} holds no measured case; "
                 f"{args.markdown} left as it was")
    ctx = results.get("context", {})
    cpu = lscpu()
    # The measuring machine's model, where the harness recorded it (lscpu describes the
    # machine that runs this script, which may be another one)
    if ctx.get("cpu_model"):
        cpu["Model name"] = ctx["cpu_model"]
    by_family = {}
    for r in rows:
        by_family.setdefault(r["parts"][0], []).append(r)

    md = [BEGIN, "",
          f"Measured {ctx.get('date', '?')} with `{args.command}` "
          f"(raw results: `{os.path.relpath(args.json)}`).", "",
          f"- Machine: {cpu.get('Model name', '?')}, {cpu.get('CPU(s)', ctx.get('num_cpus', '?'))} "
          f"logical CPUs ({cpu.get('Core(s) per socket', '?')} cores per socket, "
          f"{cpu.get('Thread(s) per core', '?')} thread per core), "
          f"{cpu.get('Hypervisor vendor', 'no')} hypervisor, {ctx.get('mhz_per_cpu', '?')} MHz; "
          f"host `{ctx.get('host_name', '?')}`.",
          f"- fastcorner {ctx.get('fastcorner_version', '?')}, default kernel "
          f"`{ctx.get('fastcorner_auto_kernel', '?')}`; OpenCV {ctx.get('opencv_version', '?')}; "
          f"floor read with {ctx.get('floor_reader', '?')} loads.",
          ]
    if args.note:
        md.append(f"- {args.note}.")
    if not any("cv_ms" in r for r in rows):
        md.append("- **No cv::FAST in this run**: the harness was built without OpenCV "
                  f"(opencv_version: {ctx.get('opencv_version', '?')}), so no table has a "
                  "cv::FAST time or a ratio to it.")
        print("bench_report.py: no cv::FAST in these results", file=sys.stderr)
    failed = errored(results)
    if failed:
        md.append(f"- **{len(failed)} case(s) reported an error and are left out of every table "
                  "and mean:** " + "; ".join(f"`{n}` ({m})" for n, m in failed) + ".")
        print(f"bench_report.py: {len(failed)} case(s) reported an error", file=sys.stderr)
    md.append("")
    if "headline" in by_family:
        md += ["### fastcorner (default kernel) vs cv::FAST", "",
               "9_16, threshold 20, strict NMS, one thread each, the same pixels, both timed in "
               "the same iterations (medians). Speed-up: the median over the iterations of "
               "cv::FAST's time / fastcorner's time in that iteration (so not always the ratio "
               "of the two medians beside it), reported only where the keypoints (points, order "
               "and responses) are identical. "
               "Floor = reading the frame once.", ""]
        md += headline_table(by_family["headline"]) + [""]
    if "memory" in by_family:
        md += ["### Frames from memory: fastcorner (default kernel) vs cv::FAST", "",
               "The same, but every frame each contender reads (the floor's too) is the next "
               "of enough copies of the photograph to fill 96 MB, more than the caches hold, "
               "as a camera's or a file's frame comes from memory; above, each reads the frame "
               "the others have just read.", ""]
        md += headline_table(by_family["memory"]) + [""]
    if "threads" in by_family:
        md += ["### Threads: 1 vs 2", "",
               "Default kernel, same options, frames of 2 MP and more; all timed in the same "
               "iterations (median of the paired ratios). The yardstick cuts the frame in two "
               "row bands run by `detect_rows` on two std::threads started for each frame: "
               "what the machine could give a second thread at that moment, without "
               "fastcorner's pool.", ""]
        md += thread_table(by_family["threads"]) + [""]
    plot_groups, plot_size = {}, ""
    if "matrix" in by_family and args.per_frame:
        md += ["### Every kernel, frame by frame", "",
               "9_16, t=20, strict NMS, one thread: each kernel's time and its speed-up over "
               "cv::FAST in the same iterations (cv::FAST's time from the first kernel's "
               "case).", ""] + per_frame_table(by_family["matrix"]) + [""]
    elif "matrix" in by_family:
        sizes = sorted({r["parts"][5] for r in by_family["matrix"]}, key=size_key)
        for size in sizes:
            matrix = [r for r in by_family["matrix"] if r["parts"][5] == size
                      and r["parts"][2] == "9_16" and r["parts"][3] == "nms"]
            if not matrix:
                continue
            md += [f"### Every kernel at {size}", ""] + kernel_table(matrix, size) + [""]
            if not plot_groups:
                plot_groups, plot_size = kernel_groups(matrix), size
    if "matrix" in by_family:
        md += ["### The bars of the issues, from this run", "",
               "Every kernel measured, one thread, t=20, strict NMS, over the photographs at "
               "their own size and at 1920x1080: geometric mean (and worst frame) of cv::FAST "
               "time / kernel time (9_16 only where the keypoints are identical; 7_12 and 5_8 "
               "times only, since OpenCV's results are wrong there, SPEC section 7), and the "
               "speed against the avx2 kernel (above 1: faster than avx2), as the geometric "
               "mean of this kernel's speed-up over cv::FAST divided by avx2's, frame by "
               "frame (frames where either kernel's keypoints differ from cv::FAST's are left "
               "out): each speed-up is paired in its own iterations, while two kernels' cases "
               "run minutes apart on a machine that may be shared.", ""]
        md += bars_table(by_family["matrix"], by_family.get("baseline", []),
                         [n for n, _ in failed]) + [""]
    if "pairs" in by_family:
        md += ["### Kernel against kernel, timed in the same iterations", "",
               "9_16, t=20, strict NMS, one thread: the two kernels on the same frame in each "
               "iteration, taking turns to go first, each timed frame right after an untimed "
               "cv::FAST call on it; the speed ratio is the median of the paired times (the "
               "other kernel's over this one's: above 1, this kernel is faster), over the "
               "photographs at their own size and at 1920x1080, rounded down. Unlike the "
               "column above, no minutes pass between the two sides.", ""]
        md += pairs_table(by_family["pairs"]) + [""]
    if "baseline" in by_family:
        md += ["### sse2 kernel vs cv::FAST's SSE2 path (cv::setUseOptimized(false))", ""]
        md += baseline_table(by_family["baseline"]) + [""]
    if not plot_groups and "headline" in by_family:
        for r in by_family["headline"]:
            label = f"{r['parts'][1]} {r['parts'][2]}"
            plot_groups[label] = {"fastcorner": r["MPix_s"]}
            if "cv_MPix_s" in r:
                plot_groups[label]["cv::FAST"] = r["cv_MPix_s"]
        plot_size = "each size"
    if plot_groups and args.svg:
        svg_name = os.path.relpath(args.svg, os.path.dirname(os.path.abspath(args.markdown)) or ".")
        md += [f"![MPix/s per kernel and photograph]({svg_name})", ""]
        with open(args.svg, "w") as f:
            f.write(svg_plot(plot_groups, f"FAST-9 (9_16, t=20, strict NMS) at {plot_size}, one thread",
                             f"{cpu.get('Model name', '')}; {args.command}"))
    md.append(END)
    block = "\n".join(md)

    text = ""
    if os.path.exists(args.markdown):
        with open(args.markdown) as f:
            text = f.read()
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + block + text[text.index(END) + len(END):]
    else:
        text = (text.rstrip() + "\n\n" if text else "") + block + "\n"
    with open(args.markdown, "w") as f:
        f.write(text)
    print(f"bench_report.py: wrote {args.markdown}" + (f" and {args.svg}" if args.svg else ""),
          file=sys.stderr)


if __name__ == "__main__":
    main()
