"""The figure preamble of every study: matplotlib without a display, and the one way a figure is
written (a palette PNG)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401

def save(fig, figdir, label):
    """Writes FIGDIR/LABEL.png as a palette image (line plots need few colours: about a third of
    the bytes of a full-colour PNG, with no visible change)."""
    from PIL import Image
    path = os.path.join(figdir, label + ".png")
    fig.savefig(path, dpi=100)
    with Image.open(path) as im:
        pal = im.convert("RGB").quantize(colors=96, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    pal.save(path, optimize=True)
    print(f"wrote {path} ({os.path.getsize(path) // 1024} kB)")


def caption_note(d):
    s = d["scene"]
    return (f"shaker, width {s['box']['width']:g}σ, N = {s['grains']['count']}, "
            f"{s['run']['sample_cycles']} sampled cycles")


