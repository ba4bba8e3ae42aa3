"""Assertions on screenshots of 3-D views (Pillow images), with numpy.

Every ``assert_*`` raises AssertionError with the measured figures in its
message; the matching plain functions return those figures so a test can
print or compare them.

* blank: all pixels within ``tol`` of the background (the commonest border colour).
* pseudocolour: the foreground covers several hue bins (a lit mesh of one flat
  colour has many shades but one hue; grey, black or NaN-coloured meshes have
  no saturated pixel at all).
* colormap: the foreground's chromaticities lie on a matplotlib colormap's curve
  (Lambert shading scales a colour, it does not change its direction in RGB).
* lines: pixels near a given colour (red and green direction overlays).
* grid: bounding boxes of views arranged as rows x columns.
"""

from __future__ import annotations

import numpy as np


def to_array(img) -> np.ndarray:
    """(h, w, 3) uint8 from a PIL image or an array."""
    if isinstance(img, np.ndarray):
        return img[..., :3].astype(np.uint8)
    return np.asarray(img.convert("RGB"), dtype=np.uint8)


def background(a) -> np.ndarray:
    """The commonest colour of the one-pixel border."""
    a = to_array(a)
    border = np.concatenate([a[0], a[-1], a[:, 0], a[:, -1]]).reshape(-1, 3)
    colours, counts = np.unique(border, axis=0, return_counts=True)
    return colours[np.argmax(counts)]


def foreground_mask(a, bg=None, tol: int = 12) -> np.ndarray:
    a = to_array(a)
    bg = background(a) if bg is None else np.asarray(bg)
    return np.abs(a.astype(int) - bg.astype(int)).max(axis=2) > tol


def foreground_fraction(img, tol: int = 12) -> float:
    return float(foreground_mask(img, tol=tol).mean())


def distinct_colours(img, mask=None, levels: int = 32) -> int:
    """Number of distinct colours after quantising each channel to ``levels``."""
    a = to_array(img)
    q = (a.astype(int) * levels) // 256
    if mask is not None:
        q = q[mask]
    q = q.reshape(-1, 3)
    return len(np.unique(q[:, 0] * levels * levels + q[:, 1] * levels + q[:, 2]))


def assert_not_blank(img, min_fraction: float = 0.01, tol: int = 12, what: str = "view") -> float:
    """The view draws something: at least ``min_fraction`` of its pixels differ from the background."""
    a = to_array(img)
    frac = foreground_fraction(a, tol=tol)
    assert frac >= min_fraction, (
        f"{what} is blank: {frac:.4%} of pixels differ from the background "
        f"{tuple(int(x) for x in background(a))} (need {min_fraction:.2%})")
    return frac


def hue_histogram(img, sat_min: float = 0.25, val_min: float = 0.12, bins: int = 36,
                  tol: int = 12) -> tuple[np.ndarray, int]:
    """Shares of foreground pixels per hue bin (of saturated, not-too-dark pixels), and
    the number of foreground pixels."""
    a = to_array(img)
    mask = foreground_mask(a, tol=tol)
    px = a[mask].astype(float) / 255.0
    n = len(px)
    if n == 0:
        return np.zeros(bins), 0
    mx, mn = px.max(axis=1), px.min(axis=1)
    sat = np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)
    keep = (sat >= sat_min) & (mx >= val_min)
    px = px[keep]
    if len(px) == 0:
        return np.zeros(bins), n
    r, g, b = px[:, 0], px[:, 1], px[:, 2]
    mx, mn = mx[keep], mn[keep]
    d = np.maximum(mx - mn, 1e-9)
    h = np.where(mx == r, ((g - b) / d) % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4)) / 6.0
    hist = np.bincount(np.minimum((h * bins).astype(int), bins - 1), minlength=bins)
    return hist / n, n


def pseudocolour_stats(img, min_share: float = 0.01, **kw) -> dict:
    hist, n = hue_histogram(img, **kw)
    occupied = np.flatnonzero(hist >= min_share)
    return {
        "foreground_pixels": n,
        "hue_bins": len(occupied),
        "hues_deg": [int(i * 360 / len(hist)) for i in occupied],
        "saturated_share": float(hist.sum()),
    }


def assert_pseudocolour(img, min_hues: int = 4, min_share: float = 0.01,
                        what: str = "view") -> dict:
    """Several distinct hues (10-degree bins, each at least ``min_share`` of the foreground):
    a colormap, not one flat colour, not grey, not black."""
    s = pseudocolour_stats(img, min_share=min_share)
    assert s["hue_bins"] >= min_hues, (
        f"{what} is not pseudocoloured: {s['hue_bins']} hue bins of 10 degrees hold "
        f">= {min_share:.0%} of its {s['foreground_pixels']} foreground pixels "
        f"(hues {s['hues_deg']}, saturated share {s['saturated_share']:.1%}); need {min_hues}")
    return s


def colormap_fraction(img, cmap: str = "viridis", cos_min: float = 0.995, tol: int = 12) -> float:
    """Share of foreground pixels whose RGB direction matches some entry of ``cmap``."""
    from matplotlib import colormaps

    table = colormaps[cmap](np.linspace(0, 1, 256))[:, :3]
    table = table / np.linalg.norm(table, axis=1, keepdims=True)
    a = to_array(img)
    px = a[foreground_mask(a, tol=tol)].astype(float)
    px = px[px.max(axis=1) > 30]  # too dark to have a direction
    if len(px) == 0:
        return 0.0
    px = px / np.linalg.norm(px, axis=1, keepdims=True)
    best = (px @ table.T).max(axis=1)
    return float((best >= cos_min).mean())


def assert_colormap(img, cmap: str = "viridis", min_fraction: float = 0.8, what: str = "view") -> float:
    frac = colormap_fraction(img, cmap)
    assert frac >= min_fraction, (
        f"{what}: only {frac:.1%} of the coloured pixels lie on the {cmap} curve "
        f"(need {min_fraction:.0%})")
    return frac


def colour_pixels(img, rgb, tol: int = 60) -> int:
    """Number of pixels within ``tol`` (max channel difference) of ``rgb``."""
    a = to_array(img).astype(int)
    return int((np.abs(a - np.asarray(rgb)).max(axis=2) <= tol).sum())


def assert_colour_present(img, rgb, min_pixels: int = 30, tol: int = 60, what: str = "view") -> int:
    n = colour_pixels(img, rgb, tol=tol)
    assert n >= min_pixels, f"{what}: {n} pixels near colour {tuple(rgb)} (need {min_pixels})"
    return n


def changed_fraction(a, b, tol: int = 12) -> float:
    a, b = to_array(a), to_array(b)
    if a.shape != b.shape:
        h, w = min(a.shape[0], b.shape[0]), min(a.shape[1], b.shape[1])
        a, b = a[:h, :w], b[:h, :w]
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) > tol).mean())


def assert_changed(before, after, min_fraction: float = 0.005, what: str = "view") -> float:
    frac = changed_fraction(before, after)
    assert frac >= min_fraction, f"{what} did not change: {frac:.3%} of pixels differ"
    return frac


def assert_same(before, after, max_fraction: float = 0.001, what: str = "view") -> float:
    frac = changed_fraction(before, after)
    assert frac <= max_fraction, f"{what} changed: {frac:.3%} of pixels differ"
    return frac


def grid_shape(boxes) -> list[int]:
    """Number of boxes in each row, rows top to bottom (boxes whose vertical
    centres lie within half a box height of each other share a row)."""
    items = sorted(boxes, key=lambda b: b["y"] + b["height"] / 2)
    rows: list[list[dict]] = []
    for b in items:
        cy = b["y"] + b["height"] / 2
        if rows:
            last = rows[-1][0]
            if abs(cy - (last["y"] + last["height"] / 2)) < last["height"] / 2:
                rows[-1].append(b)
                continue
        rows.append([b])
    for r in rows:  # within a row, boxes must not overlap horizontally
        r.sort(key=lambda b: b["x"])
        for left, right in zip(r, r[1:]):
            assert left["x"] + left["width"] <= right["x"] + 1, f"overlapping views in a row: {r}"
    return [len(r) for r in rows]


def assert_grid(boxes, rows: int, cols: int, what: str = "subplot") -> None:
    shape = grid_shape(boxes)
    assert shape == [cols] * rows, (
        f"{what}: expected {rows} x {cols} views, got rows of {shape} (boxes {boxes})")


def assert_coloured_view(img, min_fraction: float = 0.01, min_hues: int = 4, what: str = "view") -> dict:
    """What every pseudocoloured view must pass: not blank, and several hues."""
    assert_not_blank(img, min_fraction=min_fraction, what=what)
    return assert_pseudocolour(img, min_hues=min_hues, what=what)


def mask_iou(a, b, tol: int = 12) -> float:
    """Intersection over union of two views' foregrounds: 1.0 for the same silhouette
    (the same pose of the same shape), whatever the colours."""
    ma, mb = foreground_mask(a, tol=tol), foreground_mask(b, tol=tol)
    return float((ma & mb).sum() / max((ma | mb).sum(), 1))
