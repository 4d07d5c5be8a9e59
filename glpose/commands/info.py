"""``glpose info``: versions and the OpenGL renderer glpose would use."""

import os
import platform

from .. import __version__
from ..evaluator import RASTER_ENV, choose_raster, requested_raster
from ..glcontext import ENV_BACKEND, ENV_DEVICE, context_info, create_context


def add_parser(sub):
    p = sub.add_parser(
        "info", help="show glpose's version and the OpenGL renderer it uses",
        description="Create glpose's headless OpenGL context (EGL, or OSMesa as a fallback) "
        "and print the renderer, version, vendor, limits and device. Fails with a message "
        f"naming what is missing when no OpenGL 4.3 context can be made. ${ENV_DEVICE} picks "
        f"the EGL device, ${ENV_BACKEND} the backend; also the rasteriser the evaluator "
        f"uses there (${RASTER_ENV} chooses it).")
    p.add_argument("--device", type=int, metavar="N",
                   help=f"EGL device index (default ${ENV_DEVICE} or the first device)")
    p.set_defaults(func=run)


def describe(info):
    """The lines ``glpose info`` prints for a :func:`glpose.glcontext.context_info` dict."""
    w, h = info["max_framebuffer_size"]
    device = "-" if info["device"] is None else info["device"]
    return [
        f"glpose {__version__} (Python {platform.python_version()}, {platform.machine()}, "
        f"{os.cpu_count()} CPUs)",
        f"GL backend:        {info['backend']}, device {device}",
        f"GL renderer:       {info['renderer']}",
        f"GL version:        {info['version']}",
        f"GL vendor:         {info['vendor']}",
        f"max texture size:  {info['max_texture_size']} px; framebuffer {w} x {h} px",
    ]


def raster_line(ctx):
    """Which rasteriser the evaluator picks on ``ctx`` (``$GLPOSE_RASTER``, else auto)."""
    try:
        asked = requested_raster()
    except ValueError as error:
        return f"rasteriser:        none ({error}: every command will refuse it)"
    source = f"${RASTER_ENV}={asked}" if RASTER_ENV in os.environ else "auto"
    return f"rasteriser:        {choose_raster(asked, ctx.info)} ({source})"


def run(args):
    ctx = create_context(device=args.device)
    try:
        for line in describe(context_info(ctx)):
            print(line)
        print(raster_line(ctx))
    finally:
        ctx.release()
    return 0
