#!/usr/bin/env python3
"""PyOpenGL's osmesa platform on softlight's libOSMesa.so.8, compared with Mesa's.

    pyopengl_osmesa.py --softlight-dir DIR --out OUT [--mesa-env VAR=VALUE]...

renders the same lit scene twice, each in a child process with
PYOPENGL_PLATFORM=osmesa: once with LD_LIBRARY_PATH=DIR, so PyOpenGL loads softlight's
libOSMesa.so.8 from DIR, and once without it, so it loads Mesa's (with the --mesa-env
settings, e.g. LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe). Each child checks from
/proc/self/maps which libOSMesa it really loaded. The test passes when the centre pixel
of softlight's image is the hand-computed value and the two images agree by the
criterion of mesa_compare (at least 99.5% of pixels within 2/255, the rest on edges).
GLU calls go through the system's libGLU, as they do for any PyOpenGL program: PyOpenGL
loads libGLU by itself, and its GL calls bind to the libOSMesa loaded first.

    pyopengl_osmesa.py --render OUT.pam

is the child: it renders and writes the image (a PAM file, rows top down).
"""
import argparse
import os
import subprocess
import sys

WIDTH = HEIGHT = 128
TOLERANCE = 2  # per channel, in 1/255 units
MIN_FRACTION_WITHIN = 0.995

# The centre of the image is the pole of the front sphere (normal (0, 0, 1)); light 0
# is directional from +z, so N.L = 1 and, with the infinite viewer, N.H = 1; light 1
# is directional from +x, so N.L = 0 there and it adds nothing. The centre is then
#   scene ambient * ambient + diffuse + specular
#   = 0.2 * 0.2 + (0.6, 0.3, 0.15) + (0.3, 0.3, 0.3) = (0.94, 0.64, 0.49)
# which rounds to (240, 163, 125); alpha is the diffuse alpha, 1.
EXPECTED_CENTRE = (240, 163, 125, 255)


def render(path):
    # PyOpenGL picks its platform at the first import of OpenGL.
    if os.environ.get("PYOPENGL_PLATFORM") != "osmesa":
        sys.exit("--render needs PYOPENGL_PLATFORM=osmesa")
    from OpenGL import GL, GLU, arrays
    from OpenGL import osmesa

    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    if not context:
        sys.exit("OSMesaCreateContextExt failed")
    buffer = arrays.GLubyteArray.zeros((HEIGHT, WIDTH, 4))
    if not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, WIDTH, HEIGHT):
        sys.exit("OSMesaMakeCurrent failed")

    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHT1)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.5, 1.5, -1.5, 1.5, -5.0, 5.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (1.0, 0.0, 0.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.3, 0.5, 0.9, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.6, 0.3, 0.15, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.3, 0.3, 0.3, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 20.0)

    quadric = GLU.gluNewQuadric()
    GLU.gluQuadricNormals(quadric, GLU.GLU_SMOOTH)
    GLU.gluSphere(quadric, 1.0, 40, 40)
    # A second sphere behind and to the upper right, and a flat-shaded lit quad strip
    # at the bottom, drawn through the Python wrappers of glBegin/glEnd.
    GL.glPushMatrix()
    GL.glTranslatef(0.9, 0.9, -1.5)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.2, 0.7, 0.3, 1.0))
    GLU.gluSphere(quadric, 0.6, 24, 16)
    GL.glPopMatrix()
    GLU.gluDeleteQuadric(quadric)
    GL.glShadeModel(GL.GL_FLAT)
    GL.glBegin(GL.GL_QUAD_STRIP)
    for i in range(9):
        x = -1.4 + 0.35 * i
        GL.glNormal3f(0.3 * ((i % 3) - 1), 0.2, 0.93)
        GL.glVertex3f(x, -1.45, 1.2)
        GL.glVertex3f(x, -1.15, 1.2)
    GL.glEnd()
    GL.glFinish()
    error = GL.glGetError()
    if error != GL.GL_NO_ERROR:
        sys.exit("GL error 0x%04x" % error)

    # Which libOSMesa (and libGLU) this process loaded.
    with open("/proc/self/maps") as maps:
        mapped = {line.split()[-1] for line in maps if "/" in line}
    print("loaded:", " ".join(sorted(p for p in mapped if "libOSMesa" in p)))
    print("GLU from:", " ".join(sorted(p for p in mapped if "libGLU" in p)) or "none")
    print("GL_VENDOR:", GL.glGetString(GL.GL_VENDOR).decode(),
          "| GL_RENDERER:", GL.glGetString(GL.GL_RENDERER).decode())

    pixels = bytes(buffer)  # bottom-up rows, as OSMesa stores them
    row = WIDTH * 4
    with open(path, "wb") as out:
        out.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n"
                  % (WIDTH, HEIGHT))
        for y in range(HEIGHT - 1, -1, -1):
            out.write(pixels[y * row:(y + 1) * row])
    osmesa.OSMesaDestroyContext(context)


def read_pam(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"ENDHDR\n") + len(b"ENDHDR\n")
    return data[end:]


def write_pam(path, pixels):
    with open(path, "wb") as out:
        out.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n"
                  % (WIDTH, HEIGHT))
        out.write(bytes(pixels))


def at(pixels, x, y, c):
    x = min(max(x, 0), WIDTH - 1)
    y = min(max(y, 0), HEIGHT - 1)
    return pixels[(y * WIDTH + x) * 4 + c]


def edge_mask(reference):
    """Pixels within one pixel of a step or crease of the reference (see mesa_compare)."""
    crease = [False] * (WIDTH * HEIGHT)
    for y in range(HEIGHT):
        for x in range(WIDTH):
            for c in range(4):
                centre = 2 * at(reference, x, y, c)
                dxx = at(reference, x - 1, y, c) - centre + at(reference, x + 1, y, c)
                dyy = at(reference, x, y - 1, c) - centre + at(reference, x, y + 1, c)
                if abs(dxx) > TOLERANCE or abs(dyy) > TOLERANCE:
                    crease[y * WIDTH + x] = True
                    break
    mask = [False] * (WIDTH * HEIGHT)
    for y in range(HEIGHT):
        for x in range(WIDTH):
            mask[y * WIDTH + x] = any(
                crease[ny * WIDTH + nx]
                for ny in range(max(y - 1, 0), min(y + 2, HEIGHT))
                for nx in range(max(x - 1, 0), min(x + 2, WIDTH)))
    return mask


def child(script, out_path, env):
    result = subprocess.run([sys.executable, script, "--render", out_path], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return result.returncode, result.stdout


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--render")
    parser.add_argument("--softlight-dir")
    parser.add_argument("--out")
    parser.add_argument("--mesa-env", action="append", default=[])
    args = parser.parse_args()
    if args.render:
        render(args.render)
        return 0
    if not args.softlight_dir or not args.out:
        parser.error("--softlight-dir and --out are required")
    softlight_dir = os.path.realpath(args.softlight_dir)
    os.makedirs(args.out, exist_ok=True)
    base = os.path.join(args.out, "pyopengl_osmesa")
    script = os.path.realpath(__file__)

    inherited = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    inherited["PYOPENGL_PLATFORM"] = "osmesa"
    softlight_env = dict(inherited)
    softlight_env["LD_LIBRARY_PATH"] = softlight_dir
    mesa_env = dict(inherited)
    for assignment in args.mesa_env:
        name, _, value = assignment.partition("=")
        mesa_env[name] = value

    images = {}
    failed = False
    for side, env in (("softlight", softlight_env), ("mesa", mesa_env)):
        path = "%s.%s.pam" % (base, side)
        if os.path.exists(path):
            os.remove(path)
        status, output = child(script, path, env)
        print("pyopengl_osmesa (%s):\n  %s" % (side, output.strip().replace("\n", "\n  ")))
        if status != 0:
            print("pyopengl_osmesa: FAILED: the %s run exited with status %d" % (side, status))
            return 1
        loaded = [line for line in output.splitlines() if line.startswith("loaded:")]
        loaded = loaded[0].split()[1:] if loaded else []
        from_softlight = any(os.path.realpath(p).startswith(softlight_dir + os.sep)
                             for p in loaded)
        if not loaded or from_softlight != (side == "softlight"):
            print("pyopengl_osmesa: FAILED: the %s run loaded %s"
                  % (side, loaded or "no libOSMesa"))
            failed = True
        images[side] = read_pam(path)

    softlight, mesa = images["softlight"], images["mesa"]
    centre = tuple(softlight[((HEIGHT // 2) * WIDTH + WIDTH // 2) * 4:][:4])
    print("pyopengl_osmesa: centre pixel %s, expected %s (+-%d)"
          % (centre, EXPECTED_CENTRE, TOLERANCE))
    if any(abs(a - b) > TOLERANCE for a, b in zip(centre, EXPECTED_CENTRE)):
        print("pyopengl_osmesa: FAILED: the centre pixel is not the hand-computed value")
        failed = True

    mask = edge_mask(mesa)
    within = edge = off_edge = max_difference = 0
    diff = bytearray(WIDTH * HEIGHT * 4)
    for i in range(WIDTH * HEIGHT):
        d = max(abs(softlight[4 * i + c] - mesa[4 * i + c]) for c in range(4))
        max_difference = max(max_difference, d)
        grey = min(255, 8 * d)
        diff[4 * i:4 * i + 4] = bytes((grey, grey, grey, 255))
        if d <= TOLERANCE:
            within += 1
        elif mask[i]:
            edge += 1
            diff[4 * i:4 * i + 4] = bytes((255, 255, 0, 255))
        else:
            off_edge += 1
            diff[4 * i:4 * i + 4] = bytes((255, 0, 0, 255))
    fraction = within / (WIDTH * HEIGHT)
    print("pyopengl_osmesa: pixels compared %d, within %d/255 %.4f%%, max channel difference %d, "
          "mismatches on edges %d, non-edge mismatches %d"
          % (WIDTH * HEIGHT, TOLERANCE, 100 * fraction, max_difference, edge, off_edge))
    if fraction < MIN_FRACTION_WITHIN or off_edge:
        print("pyopengl_osmesa: FAILED: the images differ beyond the tolerance")
        failed = True
    if failed:
        write_pam(base + ".diff.pam", diff)
        print("pyopengl_osmesa: wrote %s.{softlight,mesa,diff}.pam" % base)
        return 1
    print("pyopengl_osmesa: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
