#!/usr/bin/env python3
"""pcl_l1_skeleton_view end to end: exit statuses, then pictures rendered off-screen under
xvfb-run and read back with Pillow.

usage: check_viewer.py VIEWER SYNTH WORK_DIR

The pictures are of a synthetic Y (pcl_l1_skeleton_synth) with its true centerline as the
skeleton: one junction, three ends, three branches. Exits 77 (ctest's SKIP_RETURN_CODE) after
the exit-status checks when xvfb-run or Pillow is missing. The picture checks run as
`xvfb-run -a check_viewer.py --pictures VIEWER WORK_DIR`, so that all the pictures share one X server.
"""
import os
import shutil
import subprocess
import sys

SKIP = 77

# The viewer's colours (pcl_l1skeleton/tools/view_scene.h, docs/quality.md).
BACKGROUND = (255, 255, 255)
CLOUD = (150, 150, 150)
JUNCTION = (220, 20, 20)
END = (20, 60, 220)
PALETTE = [(255, 127, 14), (44, 160, 44), (148, 103, 189), (140, 86, 75),
           (227, 119, 194), (188, 189, 34), (23, 190, 207), (200, 150, 0)]
NON_BRANCH = (220, 20, 20)
BRANCH = (20, 170, 20)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message)
    return condition


def run(command, env=None):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, env=env, timeout=300)
    return done.returncode, done.stderr


def near(pixel, colour, tolerance):
    return all(abs(int(p) - int(c)) <= tolerance for p, c in zip(pixel, colour))


def count_near(pixels, colour, tolerance=12):
    return sum(n for pixel, n in pixels.items() if near(pixel, colour, tolerance))


def count_shaded(pixels, colour, tolerance=8):
    """Pixels of a lit sphere of this colour: the colour times a shading factor, from the
    ambient 0.35 at the rim to 1 where the sphere faces the headlight."""
    norm = sum(c * c for c in colour)
    total = 0
    for pixel, n in pixels.items():
        k = sum(p * c for p, c in zip(pixel, colour)) / norm
        if 0.3 <= k <= 1.05 and near(pixel, tuple(k * c for c in colour), tolerance):
            total += n
    return total


def histogram(path):
    """Pixel colour -> count, and the picture size."""
    from PIL import Image  # imported here: the exit-status checks run without Pillow
    with Image.open(path) as image:
        rgb = image.convert("RGB")
        counts = {}
        for count, colour in rgb.getcolors(maxcolors=rgb.width * rgb.height):
            counts[colour] = count
        return counts, rgb.size


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--pictures":
        return pictures(*sys.argv[2:])
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    viewer, synth, work = sys.argv[1:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cloud = os.path.join(work, "y.ply")
    skeleton = os.path.join(work, "y_truth.ply")
    status, err = run([synth, "y", cloud, "--points", "3000", "--truth", skeleton])
    if not check(status == 0, "pcl_l1_skeleton_synth failed: " + err):
        return 1

    # Exit statuses: read errors before any window, so no display is needed.
    missing = os.path.join(work, "missing.ply")
    shot = os.path.join(work, "never.png")
    status, err = run([viewer, missing, skeleton, "--screenshot", shot])
    check(status == 1 and "missing.ply" in err, "missing cloud: status %d, %r" % (status, err))
    status, err = run([viewer, cloud, missing, "--screenshot", shot])
    check(status == 1 and "missing.ply" in err, "missing skeleton: status %d, %r" % (status, err))
    for bad in (["--bogus"], ["--size", "800"], ["--size", "8x8"], ["--screenshot", "x.jpg"],
                ["--screenshot"], ["--seed", "-1"], ["--seed", "x"], ["--seed"],
                ["--seed", "3", "--screenshot", shot], []):
        arguments = [cloud] if bad == [] else [cloud, skeleton] + bad
        status, err = run([viewer] + arguments)
        check(status == 2, "options %r: status %d (expected 2), %r" % (bad, status, err))
    no_display = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    status, err = run([viewer, cloud, skeleton, "--screenshot", shot], env=no_display)
    check(status == 1 and "display" in err, "no display: status %d, %r" % (status, err))
    check(not os.path.exists(shot), "a failed run left " + shot)

    if shutil.which("xvfb-run") is None:
        print("SKIP: xvfb-run not found (scripts/install_dependencies.sh installs xvfb)")
        return 1 if failures else SKIP
    try:
        import PIL  # noqa: F401
    except ImportError:
        print("SKIP: Pillow not found (python3-pil)")
        return 1 if failures else SKIP
    if failures:
        return 1
    done = subprocess.run(["xvfb-run", "-a", sys.executable, os.path.abspath(__file__),
                           "--pictures", viewer, work], timeout=600)
    return done.returncode


def pictures(viewer, work):
    """The picture checks, on the X display of the environment."""
    cloud = os.path.join(work, "y.ply")
    skeleton = os.path.join(work, "y_truth.ply")

    def render(name, *options, size="400x300"):
        path = os.path.join(work, name)
        status, err = run([viewer, cloud] + list(options) +
                          ["--size", size, "--screenshot", path])
        check(status == 0, "%s: status %d, %r" % (name, status, err))
        return path

    # The skeleton picture: the cloud, the three branch colours, the junction and the ends.
    plain = render("plain.png", skeleton)
    if os.path.exists(plain):
        pixels, size = histogram(plain)
        total = size[0] * size[1]
        check(size == (400, 300), "plain.png is %dx%d, not 400x300" % size)
        background = pixels.get(BACKGROUND, 0)
        check(total - background > 0.03 * total,
              "plain.png: only %d non-background pixels" % (total - background))
        check(len(pixels) >= 20, "plain.png: only %d distinct colours" % len(pixels))
        check(count_near(pixels, CLOUD, 4) > 200, "plain.png: no grey cloud")
        check(count_shaded(pixels, JUNCTION) >= 20, "plain.png: no junction red")
        # Three end spheres against one junction sphere.
        check(count_shaded(pixels, END) >= 60, "plain.png: no end blue")
        for branch in range(3):
            check(count_near(pixels, PALETTE[branch], 4) >= 20,
                  "plain.png: no pixel of branch %d's colour %r" % (branch, PALETTE[branch]))
        # The truth has three branches: no colour of a fourth one.
        for branch in range(3, len(PALETTE)):
            check(count_near(pixels, PALETTE[branch], 4) < 5,
                  "plain.png: colour of branch %d, which does not exist" % branch)

    # Size option and --radius: translucent spheres tint more of the picture.
    radius = render("radius.png", skeleton, "--radius", size="400x300")
    wide = render("wide.png", skeleton, size="320x200")
    if os.path.exists(radius) and os.path.exists(plain):
        with_radius, _ = histogram(radius)
        without, _ = histogram(plain)
        check(with_radius.get(BACKGROUND, 0) < without.get(BACKGROUND, 0) - 500,
              "radius.png: the radius spheres cover no more than plain.png")
    if os.path.exists(wide):
        check(histogram(wide)[1] == (320, 200), "wide.png is not 320x200")

    # The contraction: a picture per stage, red samples first, green branches at the end.
    final = render("contraction.png", "--contraction")
    stages = sorted(f for f in os.listdir(work) if f.startswith("contraction_stage"))
    check(len(stages) >= 2, "contraction: %d stage pictures" % len(stages))
    check(stages == ["contraction_stage%02d.png" % k for k in range(len(stages))],
          "contraction: stage pictures not numbered 00, 01, ...: %r" % stages)
    if stages:
        first, _ = histogram(os.path.join(work, stages[0]))
        last, _ = histogram(os.path.join(work, stages[-1]))
        check(count_near(first, NON_BRANCH) > 100, "first stage: no red non-branch samples")
        check(count_near(last, BRANCH) > 100, "last stage: no green branch samples")
        check(count_near(last, BRANCH) > count_near(first, BRANCH),
              "no more branch samples at the last stage than at the first")
    if os.path.exists(final):
        pixels, _ = histogram(final)
        check(count_near(pixels, BRANCH) > 50, "contraction.png: no green branch samples")
        check(count_shaded(pixels, JUNCTION) >= 20, "contraction.png: no junction of the skeleton")

    # Another draw of the samples (--seed): another contraction, the same one every time.
    seeded = render("seeded.png", "--contraction", "--seed", "5")
    again = render("seeded_again.png", "--contraction", "--seed", "5")
    if all(os.path.exists(p) for p in (seeded, again, final)):
        check(histogram(seeded) == histogram(again), "--seed 5: two runs differ")
        check(histogram(seeded) != histogram(final), "--seed 5: the same picture as seed 0")

    print("%d check(s) failed" % len(failures) if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
