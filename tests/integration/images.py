"""Test images: binary PGM files, and textured stereo pairs of a known disparity."""
import random


def write_pgm(path, w, h, pixels):
    path.write_bytes(b"P5\n%d %d\n255\n" % (w, h) + bytes(pixels))


def read_pgm(path):
    """(width, height, maxval, pixel bytes) of a binary PGM; '#' comments allowed."""
    data = path.read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P5"
    w, h, maxval = map(int, fields[1:])
    return w, h, maxval, data[pos + 1:]


def read_pgm8(path):
    """(width, height, pixel bytes) of an 8-bit binary PGM."""
    w, h, maxval, pixels = read_pgm(path)
    assert maxval == 255
    return w, h, pixels


def shifted_pair(folder, w, h, shift, seed):
    """A random texture as the left image and the same texture seen `shift`
    pixels further as the right one (its last `shift` columns repeat the
    texture's edge): disparity `shift` wherever a window sees the texture."""
    rng = random.Random(seed)
    left = [rng.randrange(256) for _ in range(w * h)]
    right = [left[y * w + min(w - 1, x + shift)] for y in range(h) for x in range(w)]
    write_pgm(folder / "left.pgm", w, h, left)
    write_pgm(folder / "right.pgm", w, h, right)
    return folder / "left.pgm", folder / "right.pgm"
