"""Contact sheet of one frame of a recording with silhouette outlines, for a human check.

    python tools/segment_preview.py --out /tmp/segment_preview.png
    python tools/segment_preview.py --data ../shared/data/utrecht --frame 200 --method background

Per camera: the frame with the cleaned mask's outline (green), the outline of what clean-up
removed from the raw mask (red), the projection of the data README's person location (cyan
cross), and a title with the component count and foreground share. Not committed output.
"""

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from glpose.calibration import load_rig  # noqa: E402
from glpose.segment import Segmenter  # noqa: E402
from glpose.video import MultiCameraFrames, layout_paths  # noqa: E402

PERSON_MM = (340.0, 40.0, -800.0)  # the Utrecht README's person location, millimetres


def panel(image, raw, mask, camera, title):
    out = image.copy()
    removed = (raw & ~mask).astype(np.uint8)
    contours, _ = cv2.findContours(removed, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
    cv2.drawContours(out, contours, -1, (0, 0, 255), 1)
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_CCOMP, cv2.CHAIN_APPROX_NONE)
    cv2.drawContours(out, contours, -1, (0, 255, 0), 1)
    u, v = camera.project(np.array(PERSON_MM) / 1000.0).round().astype(int)
    cv2.drawMarker(out, (int(u), int(v)), (255, 255, 0), cv2.MARKER_CROSS, 14, 2)
    cv2.rectangle(out, (0, 0), (out.shape[1], 22), (0, 0, 0), -1)
    cv2.putText(out, title, (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1,
                cv2.LINE_AA)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "utrecht"))
    parser.add_argument("--units", default="mm")
    parser.add_argument("--frame", type=int, default=200)
    parser.add_argument("--method", default="background")
    parser.add_argument("--out", default="/tmp/segment_preview.png")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    args = parser.parse_args(argv)
    out = Path(args.out)
    if out.exists() and not args.overwrite:
        sys.exit(f"{out} exists; pass --overwrite to replace it")

    rig = load_rig(args.data, units=args.units)
    options = {}
    if args.method == "background":
        options["plates"] = layout_paths(args.data, rig, stem="background")
    segmenter = Segmenter(args.method, **options)
    with MultiCameraFrames(args.data, rig, frames=[args.frame]) as frames:
        (_, images), = list(frames)
    panels = []
    for camera in rig:
        image = images[camera.name]
        raw = segmenter.raw_mask(image, camera.name)
        mask = segmenter.mask(image, camera.name)
        n, _, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
        title = (f"{camera.name} frame {args.frame}: {n - 1} component(s), "
                 f"{100 * mask.mean():.1f}% fg, raw {100 * raw.mean():.1f}%")
        panels.append(panel(image, raw, mask, camera, title))
        print(title)
    while len(panels) % 2:
        panels.append(np.zeros_like(panels[0]))
    sheet = np.vstack([np.hstack(panels[i:i + 2]) for i in range(0, len(panels), 2)])
    cv2.imwrite(str(out), sheet)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
