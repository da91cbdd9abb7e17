from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"


@pytest.fixture(scope="session")
def configs_dir() -> Path:
    return CONFIGS


def assert_drawn(png: Path, min_inked: float = 0.015) -> None:
    """A PNG that shows a drawing: it decodes, is at least 300 x 200 pixels, and more than
    ``min_inked`` of its pixels are not background (an empty 7 x 4 in axes frame with its ticks inks
    1.1 %, one line in it 2.1 %)."""
    import matplotlib.image
    import numpy as np

    img = matplotlib.image.imread(png)
    assert img.ndim == 3 and img.shape[0] >= 200 and img.shape[1] >= 300, f"{png.name}: {img.shape}"
    rgb = img[..., :3]
    background = np.median(rgb.reshape(-1, 3), axis=0)
    inked = float(np.mean(np.abs(rgb - background).max(axis=2) > 0.1))
    assert inked > min_inked, f"{png.name}: only {100 * inked:.2f} % of the pixels are drawn"
