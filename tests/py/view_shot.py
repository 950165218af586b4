"""view_shot.py - pixel checks of view_node's window in screenshots (tests/test_view_window.sh).

  view_shot.py panel SHOT SIZE        the profile plots are drawn right of the tissue
  view_shot.py tissue SHOT REF        the tissue of REF (epi_render's PNG of the same cycle)
                                      is in SHOT, pixel for pixel, with cells and plots
  view_shot.py refusal BEFORE AFTER SIZE   red text (a refusal) appeared in the controls

The window paints its frame 1:1 at the top left of its drawing area (view_node/window.c),
and the frame is the tissue picture with the panel (EPI_VIEW_PANEL_W = 380 px) on its
right; without a window manager the window sits at the top left of the screen.  Exit 0
when the check holds, 1 (with what was measured) when it does not.
"""
import sys

import numpy as np
from PIL import Image

PANEL_W = 380


def load(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def plot_pixels(panel):
    """The plotted points and error bars of the panel (its blue, 0.1 0.2 0.7)."""
    return int(((panel[..., 2] > 120) & (panel[..., 0] < 80)).sum())


def panel(shot, size):
    v = load(shot)
    assert size <= 520, "the tissue picture is SIZE wide only up to 520 px (render/draw.c)"
    tw = size
    n = plot_pixels(v[:size, tw:tw + PANEL_W])
    print("panel plot pixels:", n)
    return n > 100


def tissue(shot, ref):
    v, r = load(shot), load(ref)
    h, w = r.shape[:2]
    # where the frame is: the offset (within a few pixels of the corner) where it matches best
    best = min((np.abs(v[dy:dy + h, dx:dx + w] - r).max(), dx, dy)
               for dy in range(0, 16) for dx in range(0, 16))
    diff, dx, dy = best
    print("tissue at offset", (dx, dy), "max difference from epi_render:", diff)
    if diff != 0:
        return False
    t = v[dy:dy + h, dx:dx + w]
    # cells: red-shaded pixels (R high, G and B lower) cover a good part, in many shades
    red = (t[..., 0] > 150) & (t[..., 1] < t[..., 0] - 40)
    shades = len({tuple(p) for p in t[red][::7]})
    print("cell pixels:", round(red.mean(), 3), "shades:", shades,
          "spread:", round(t[red].std(axis=0).max(), 1))
    n = plot_pixels(v[dy:dy + h, dx + w:dx + w + PANEL_W])
    print("panel plot pixels:", n)
    return red.mean() > 0.1 and shades > 20 and t[red].std(axis=0).max() > 5 and n > 100


def refusal(before, after, size):
    x0 = size + PANEL_W  # the controls are right of the frame
    def red_text(path):
        c = load(path)[:, x0:]
        return int(((c[..., 0] > 150) & (c[..., 1] < 80) & (c[..., 2] < 80)).sum())
    b, a = red_text(before), red_text(after)
    print("red text pixels in the controls: before", b, "after", a)
    return a > b + 30


def main(argv):
    mode = argv[1]
    if mode == "panel":
        good = panel(argv[2], int(argv[3]))
    elif mode == "tissue":
        good = tissue(argv[2], argv[3])
    elif mode == "refusal":
        good = refusal(argv[2], argv[3], int(argv[4]))
    else:
        sys.exit("view_shot.py: unknown mode %r" % mode)
    return 0 if good else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
