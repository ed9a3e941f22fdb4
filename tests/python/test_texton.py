"""pcl_terrain.TextonClassifier and load_image against pcl_terrain_texton, and on synthetic arrays."""
import json
import shutil
import subprocess

import numpy as np
import pytest

import pcl_terrain
from conftest import SOURCE, run_json, tool, without_times

PHOTOS = SOURCE.parent / "shared" / "data" / "textures" / "deep_pavements_dev"
# Small and fast, and the same on both sides: the tool's option names with '-' as '_'.
OPTIONS = {"max_side": 128, "textons": 32, "colour_textons": 8}


def texture(kind, rng, size=64):
    """A 64 x 64 RGB float image of one of three textures with random phase, period and noise."""
    y, x = np.mgrid[0:size, 0:size].astype(np.float64)
    period = rng.uniform(6.0, 9.0)
    phase = rng.uniform(0.0, 2.0 * np.pi)
    if kind == "rows":
        gray = 0.5 + 0.35 * np.sin(2.0 * np.pi * y / period + phase)
    elif kind == "columns":
        gray = 0.5 + 0.35 * np.sin(2.0 * np.pi * x / period + phase)
    else:  # speckle: no orientation at all
        gray = rng.uniform(0.15, 0.85, (size, size))
    gray = np.clip(gray + rng.normal(0.0, 0.04, gray.shape), 0.0, 1.0)
    return np.repeat(gray[:, :, None], 3, axis=2).astype(np.float32)


KINDS = ["columns", "rows", "speckle"]


def synthetic_set(seed, per_class):
    rng = np.random.default_rng(seed)
    images, labels = [], []
    for kind in KINDS:
        for _ in range(per_class):
            images.append(texture(kind, rng))
            labels.append(kind)
    return images, labels


@pytest.fixture(scope="module")
def trained():
    images, labels = synthetic_set(seed=1, per_class=6)
    c = pcl_terrain.TextonClassifier(preset="gray", textons=24)
    c.train(images, labels)
    return c


def test_synthetic_textures_are_told_apart_on_unseen_seeds(trained):
    # Train on seed 1, test on seed 2: no test image was seen in training.
    images, labels = synthetic_set(seed=2, per_class=4)
    predicted = [trained.classify(im)["label"] for im in images]
    assert predicted == labels
    assert trained.classes == sorted(KINDS)


def test_uint8_and_gray_arrays_match_float_rgb(trained):
    rng = np.random.default_rng(3)
    image = texture("rows", rng)
    as_uint8 = np.round(image * 255.0).astype(np.uint8)
    # The PNG reader's scaling: uint8 / 255 exactly.
    reference = trained.classify(as_uint8.astype(np.float32) / np.float32(255.0))
    assert trained.classify(as_uint8) == reference
    assert trained.classify(np.ascontiguousarray(as_uint8[:, :, 0])) == reference
    # A strided (non-contiguous) view classifies as its copy.
    wide = np.zeros((64, 128, 3), np.float32)
    wide[:, ::2] = image
    assert trained.classify(wide[:, ::2]) == trained.classify(image)


def test_views_train_and_classify():
    rng = np.random.default_rng(4)
    samples = [[texture(k, rng), texture(k, rng)] for k in KINDS for _ in range(4)]
    labels = [k for k in KINDS for _ in range(4)]
    c = pcl_terrain.TextonClassifier(preset="gray", textons=24)
    c.train(samples, labels)
    rng = np.random.default_rng(5)
    for kind in KINDS:
        assert c.classify([texture(kind, rng), texture(kind, rng)])["label"] == kind


def test_save_load_round_trip(trained, tmp_path):
    path = tmp_path / "model.json"
    trained.save(str(path))
    loaded = pcl_terrain.TextonClassifier.load(str(path))
    rng = np.random.default_rng(6)
    for kind in KINDS:
        image = texture(kind, rng)
        assert loaded.classify(image) == trained.classify(image)
    assert loaded.params == trained.params
    tmap = loaded.texton_map(image)
    assert tmap.shape == (64, 64) and tmap.dtype == np.int32
    assert 0 <= tmap.min() and tmap.max() < 24


@pytest.mark.parametrize(
    "image, message",
    [
        (np.zeros((64,), np.float32), "expected an (H, W), (H, W, 3) or (H, W, 4) array"),
        (np.zeros((64, 64, 5), np.float32), "expected 3 (RGB) or 4 (RGBA) channels, got 5"),
        (np.zeros((64, 64, 3), np.int16), "is not uint8, float32 or float64"),
        (np.full((64, 64, 3), np.nan, np.float32), "holds NaN or infinite values"),
        (np.zeros((4, 64, 3), np.float32), "64x4 px is smaller than 8 px a side"),
    ],
)
def test_bad_images_raise_clear_errors(trained, image, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        trained.classify(image)


def test_bad_calls_raise_clear_errors(tmp_path):
    with pytest.raises(ValueError, match="not trained"):
        pcl_terrain.TextonClassifier().classify(np.zeros((16, 16, 3), np.float32))
    with pytest.raises(ValueError, match="2 samples but 1 labels"):
        pcl_terrain.TextonClassifier().train([np.zeros((16, 16)), np.zeros((16, 16))], ["a"])
    with pytest.raises(ValueError, match="sample 0: a sample needs at least one view"):
        pcl_terrain.TextonClassifier().train([[]], ["a"])
    with pytest.raises(ValueError, match="textonz"):
        pcl_terrain.TextonClassifier(textonz=3)
    with pytest.raises(ValueError, match="bank"):
        pcl_terrain.TextonClassifier(bank="gabor")
    with pytest.raises(ValueError, match="tile: not an option here"):
        pcl_terrain.TextonClassifier(tile=32)
    missing = tmp_path / "missing.png"
    with pytest.raises(ValueError, match=str(missing)):
        pcl_terrain.load_image(str(missing))
    with pytest.raises(ValueError, match=str(tmp_path / "missing.json")):
        pcl_terrain.TextonClassifier.load(str(tmp_path / "missing.json"))


def copy_photos(tmp_path):
    """3 classes x 5 training photos, 2 test photos each, copied from the real-photo folder."""
    if not PHOTOS.is_dir():
        pytest.skip(f"{PHOTOS} is absent")
    train, test = tmp_path / "train", tmp_path / "test"
    for cls in ["asphalt", "grass", "gravel"]:
        photos = sorted((PHOTOS / cls).glob("*.png"))
        (train / cls).mkdir(parents=True)
        test.mkdir(exist_ok=True)
        for p in photos[:5]:
            shutil.copy(p, train / cls / p.name)
        for p in photos[5:7]:
            shutil.copy(p, test / f"{cls}_{p.name}")
    return train, test


def test_equals_the_tool_on_real_photos(tmp_path):
    texton = tool("pcl_terrain_texton")
    train, test = copy_photos(tmp_path)
    tool_model = tmp_path / "tool.json"
    args = [texton, "train", str(train), "-o", str(tool_model), "--json"]
    for k, v in OPTIONS.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    subprocess.run(args, check=True, capture_output=True)

    files = sorted(train.glob("*/*.png"))  # the tool's order: class, then file name
    c = pcl_terrain.TextonClassifier(**OPTIONS)
    c.train([pcl_terrain.load_image(str(f)) for f in files], [f.parent.name for f in files])
    py_model = tmp_path / "py.json"
    c.save(str(py_model))
    # The same photos and options make the same model, to the byte.
    assert py_model.read_bytes() == tool_model.read_bytes()

    records, code = run_json([texton, "classify", "-m", str(tool_model), str(test), "--json"])
    assert code == 0 and len(records) == 6
    from_tool = pcl_terrain.TextonClassifier.load(str(tool_model))
    for record in records:
        expected = {k: v for k, v in without_times(record).items() if k != "file"}
        image = pcl_terrain.load_image(record["file"])
        assert from_tool.classify(image) == expected
        assert c.classify(image) == expected
    assert json.loads(tool_model.read_text())["tool"]["max_side"] == 128
