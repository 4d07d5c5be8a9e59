"""The one owner of OpenGL contexts: headless EGL, with OSMesa as a fallback.

Everything else in glpose receives a ``moderngl.Context``; only this module makes one.

EGL (primary)
    ``moderngl.create_context(standalone=True, backend="egl", require=430)`` through
    glcontext's EGL backend: Mesa llvmpipe on CPU-only hosts, NVIDIA's EGL on GPU hosts.
    The device is chosen by index (``eglQueryDevicesEXT`` order), from the ``device``
    argument or the environment variable :data:`ENV_DEVICE`.
OSMesa (fallback)
    glcontext has no OSMesa backend (``backend="osmesa"`` raises "Cannot find supported
    backend"), but moderngl can adopt any current context through a loader object
    (``moderngl.init_context(loader)``). :class:`_OSMesaLoader` creates an OSMesa core-profile
    context with ctypes, makes it current on a small host buffer and hands moderngl
    ``OSMesaGetProcAddress``. glpose only renders into its own framebuffers, so the host buffer
    is never read. The library is Debian's ``libosmesa6`` (``libOSMesa.so.8``) or the file named
    by :data:`ENV_OSMESA`. ``create_context`` makes one only when EGL fails (or when asked), so
    the two are not mixed in one process (they would share Mesa's ``libglapi`` dispatch;
    untested).

Current context: a process may hold several contexts (tests, pyrender), and moderngl calls go
to whichever is current. glpose's public GL entry points call :func:`activate` first (about
3 µs on EGL). They do not use ``with ctx:``: glcontext's ``__exit__`` leaves *no* context
current (moderngl 5.13 / glcontext 3.1), which breaks the caller's later calls and nested use.
"""

import ctypes
import ctypes.util
import glob
import logging
import os

from .errors import GlposeError

log = logging.getLogger(__name__)

REQUIRED_GL = 430  # compute shaders, SSBOs, early_fragment_tests: OpenGL 4.3 core
ENV_DEVICE = "GLPOSE_EGL_DEVICE"  # EGL device index (eglQueryDevicesEXT order)
ENV_BACKEND = "GLPOSE_GL_BACKEND"  # "egl", "osmesa" or "auto" (EGL, then OSMesa)
ENV_OSMESA = "GLPOSE_OSMESA_LIBRARY"  # path of libOSMesa.so when not on the loader path
BACKENDS = ("auto", "egl", "osmesa")
INSTALL_HINT = (
    "On Debian/Ubuntu install the EGL loader, Mesa's EGL vendor and its drivers: "
    "`apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri` (software rendering with "
    "llvmpipe), or the NVIDIA driver's EGL libraries on a GPU host"
)
_VENDOR_DIRS = ("/usr/share/glvnd/egl_vendor.d", "/etc/glvnd/egl_vendor.d")

# OSMesa enums (GL/osmesa.h)
_OSMESA_FORMAT, _OSMESA_RGBA, _OSMESA_DEPTH_BITS = 0x22, 0x1908, 0x30
_OSMESA_PROFILE, _OSMESA_CORE_PROFILE = 0x33, 0x34
_OSMESA_MAJOR, _OSMESA_MINOR = 0x36, 0x37
_GL_UNSIGNED_BYTE = 0x1401


class GLContextError(GlposeError):
    """No OpenGL 4.3 context could be created; the message says what is missing."""


def _device_index(device):
    value = device if device is not None else os.environ.get(ENV_DEVICE)
    if value is None or value == "":
        return None
    try:
        index = int(value)
    except (TypeError, ValueError):
        raise ValueError(
            f"EGL device must be a non-negative integer index, found {value!r}"
            + (f" (from ${ENV_DEVICE})" if device is None else "")
        ) from None
    if index < 0:
        raise ValueError(f"EGL device must be a non-negative integer index, found {index}")
    return index


def _explain_egl(error, device):
    """Turn glcontext's terse EGL exception into what is missing and how to fix it."""
    text = str(error)
    if ctypes.util.find_library("EGL") is None or "not loaded" in text:
        what = "libEGL (the EGL loader, Debian package libegl1) was not found"
    elif "found 0 devices" in text:
        vendors = [f for d in _VENDOR_DIRS for f in glob.glob(os.path.join(d, "*.json"))]
        what = ("EGL found no rendering device" + (
            "" if vendors else f": no EGL vendor is registered in {' or '.join(_VENDOR_DIRS)}"
        ) + " (Mesa's libegl-mesa0 or NVIDIA's EGL vendor)")
    elif "requested device index" in text:
        return f"EGL device {device} does not exist: {text} (set ${ENV_DEVICE} to a valid index)"
    elif "eglCreateContext" in text or "version" in text.lower():
        major, minor = divmod(REQUIRED_GL // 10, 10)
        what = (f"the EGL driver cannot make an OpenGL {major}.{minor} "
                "core context (glpose needs compute shaders and SSBOs; Mesa >= 20 llvmpipe or "
                "an NVIDIA driver has them)")
    else:
        what = "EGL context creation failed"
    return f"{what}. EGL said: {text}. {INSTALL_HINT}."


def _egl_context(device):
    import moderngl

    index = _device_index(device)
    kwargs = {} if index is None else {"device_index": index}
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl", require=REQUIRED_GL, **kwargs)
    except Exception as e:  # glcontext raises bare Exception
        raise GLContextError(_explain_egl(e, index)) from e
    ctx.extra = {"backend": "egl", "device": 0 if index is None else index}
    return ctx


class _OSMesaLoader:
    """A current OSMesa context presented to moderngl as a function loader."""

    def __init__(self, path, size=(16, 16)):
        lib = ctypes.CDLL(path)
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int,
                                          ctypes.c_int, ctypes.c_int]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaGetCurrentContext.restype = ctypes.c_void_p
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        major, minor = divmod(REQUIRED_GL // 10, 10)
        attrs = (ctypes.c_int * 11)(_OSMESA_FORMAT, _OSMESA_RGBA, _OSMESA_DEPTH_BITS, 24,
                                    _OSMESA_PROFILE, _OSMESA_CORE_PROFILE, _OSMESA_MAJOR, major,
                                    _OSMESA_MINOR, minor, 0)
        self.lib, self.size = lib, size
        self.handle = lib.OSMesaCreateContextAttribs(attrs, None)
        if not self.handle:
            raise RuntimeError(f"OSMesaCreateContextAttribs could not make a {major}.{minor} core "
                               "context")
        self.buffer = (ctypes.c_ubyte * (4 * size[0] * size[1]))()
        self._previous = []
        self._make_current()

    def _make_current(self):
        if not self.lib.OSMesaMakeCurrent(self.handle, self.buffer, _GL_UNSIGNED_BYTE, *self.size):
            raise RuntimeError("OSMesaMakeCurrent failed")

    def load_opengl_function(self, name):
        return self.lib.OSMesaGetProcAddress(name.encode()) or 0

    def __enter__(self):
        self._previous.append(self.lib.OSMesaGetCurrentContext())
        self._make_current()

    def __exit__(self, *exc):
        self._previous.pop()  # stay current (see the module docstring on activate)

    def release(self):
        if self.handle:
            self.lib.OSMesaDestroyContext(self.handle)
            self.handle = None


def osmesa_library():
    """Path of libOSMesa (``$GLPOSE_OSMESA_LIBRARY`` or the loader's), or None."""
    return os.environ.get(ENV_OSMESA) or ctypes.util.find_library("OSMesa")


def _osmesa_context():
    import moderngl

    path = osmesa_library()
    if not path:
        raise GLContextError(
            "libOSMesa was not found (Debian/Ubuntu: `apt-get install libosmesa6`, or set "
            f"${ENV_OSMESA} to the library's path)"
        )
    try:
        loader = _OSMesaLoader(path)
        moderngl.init_context(loader)
        ctx = moderngl.get_context()
    except Exception as e:
        raise GLContextError(
            f"OSMesa ({path}) could not make an OpenGL 4.3 core context: {e}") from e
    if ctx.version_code < REQUIRED_GL:
        found = ctx.version_code
        ctx.release()
        raise GLContextError(f"OSMesa ({path}) gives OpenGL {found}, glpose needs {REQUIRED_GL}")
    ctx.extra = {"backend": "osmesa", "device": None, "library": path, "loader": loader}
    return ctx


def create_context(device=None, backend=None):
    """Create a standalone (headless) OpenGL 4.3 core context.

    Parameters
    ----------
    device : int, optional
        EGL device index; default ``$GLPOSE_EGL_DEVICE`` or the first device.
    backend : {"auto", "egl", "osmesa"}, optional
        Default ``$GLPOSE_GL_BACKEND`` or ``"auto"``: EGL, and OSMesa when EGL fails.

    Returns
    -------
    moderngl.Context
        ``ctx.extra`` is a dict with ``"backend"`` and ``"device"``. The caller owns the
        context and releases it with ``ctx.release()``.

    Raises
    ------
    GLContextError
        When no context can be made; the message names what is missing (libEGL, an EGL
        vendor, OpenGL 4.3, libOSMesa) and the Debian/Ubuntu packages that provide it.
    ValueError
        For a malformed device index or an unknown backend.
    """
    backend = (backend or os.environ.get(ENV_BACKEND) or "auto").lower()
    if backend not in BACKENDS:
        raise ValueError(f"unknown GL backend {backend!r}; valid backends: {', '.join(BACKENDS)}")
    if backend == "osmesa":
        ctx = _osmesa_context()
    else:
        try:
            ctx = _egl_context(device)
        except GLContextError as egl_error:
            if backend == "egl" or _device_index(device) is not None or not osmesa_library():
                raise
            log.info("EGL failed (%s); trying OSMesa", egl_error)
            try:
                ctx = _osmesa_context()
            except GLContextError as osmesa_error:
                raise GLContextError(f"{egl_error} The OSMesa fallback failed too: "
                                     f"{osmesa_error}") from osmesa_error
    info = ctx.info
    log.info("OpenGL context (%s): %s, %s", ctx.extra["backend"], info["GL_RENDERER"],
             info["GL_VERSION"])
    return ctx


def activate(ctx):
    """Make ``ctx`` the current context of this thread, and leave it current.

    Parameters
    ----------
    ctx : moderngl.Context

    Returns
    -------
    moderngl.Context
        ``ctx``, for chaining.
    """
    ctx.__enter__()  # makes current; the matching __exit__ would un-current it (module doc)
    return ctx


def flush(ctx):
    """``glFlush`` on the current context: start executing queued commands without waiting.

    moderngl 5.13 has no flush; the function comes from OSMesa's loader or, for EGL (and any
    context this module did not make), from libGL, whose GLVND entry points dispatch to the
    current context (glcontext's EGL backend loads GL functions from the same library).
    """
    extra = ctx.extra if isinstance(ctx.extra, dict) else {}
    loader = extra.get("loader")
    key = id(loader) if loader is not None else "libGL"
    fn = _FLUSH.get(key)
    if fn is None:
        if loader is not None:
            address = loader.load_opengl_function("glFlush")
        else:
            libgl = ctypes.util.find_library("GL")
            address = ctypes.cast(ctypes.CDLL(libgl).glFlush, ctypes.c_void_p).value if libgl else 0
        fn = _FLUSH[key] = ctypes.CFUNCTYPE(None)(address) if address else (lambda: None)
    fn()


_FLUSH = {}  # "libGL" or id(OSMesa loader) -> glFlush


def context_info(ctx):
    """What ``glpose info`` prints about a context.

    Returns
    -------
    dict
        ``backend``, ``device`` (EGL index or None), ``renderer``, ``vendor``, ``version``
        (GL_* strings), ``version_code`` (e.g. 450), ``max_texture_size`` (pixels),
        ``max_framebuffer_size`` ((width, height) pixels) and ``max_compute_work_groups``.
    """
    info = ctx.info
    extra = ctx.extra if isinstance(ctx.extra, dict) else {}
    return {
        "backend": extra.get("backend", "unknown"),
        "device": extra.get("device"),
        "renderer": info["GL_RENDERER"],
        "vendor": info["GL_VENDOR"],
        "version": info["GL_VERSION"],
        "version_code": ctx.version_code,
        "max_texture_size": int(info["GL_MAX_TEXTURE_SIZE"]),
        "max_framebuffer_size": (int(info.get("GL_MAX_FRAMEBUFFER_WIDTH", 0)),
                                 int(info.get("GL_MAX_FRAMEBUFFER_HEIGHT", 0))),
        "max_compute_work_groups": int(info["GL_MAX_COMPUTE_WORK_GROUP_COUNT"][0]),
    }
