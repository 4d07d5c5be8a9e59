"""One cached loader for the GLSL files in ``shaders/``.

Programs are compiled once per (context, file names, defines, version) and kept until
:func:`release_programs` (the pattern of pyrender's ``ShaderProgramCache``). Shared code lives
in the ``shaders/*.glsl`` files named in :data:`INCLUDES` and is pulled in with
``#include "name.glsl"``: they are registered in the context's ``ctx.includes`` before the
first compile (moderngl resolves the includes itself). Defines are inserted as
``#define NAME VALUE`` lines right after the ``#version`` line, so a shader can ``#ifdef`` on
them.
"""

import weakref

from .resources import shader_path

INCLUDES = ("glpose_common.glsl",)  # shared GLSL, available to every shader via #include

_STAGES = ("vertex_shader", "fragment_shader", "geometry_shader", "compute_shader")
_cache = weakref.WeakKeyDictionary()  # ctx -> {(files, defines): program}
_sources = {}  # file name -> text (files do not change while glpose runs)


def _read(name):
    if name not in _sources:
        _sources[name] = shader_path(name).read_text(encoding="utf-8")
    return _sources[name]


def _with_defines(source, defines, name, version=None):
    if not defines and version is None:
        return source
    lines = source.splitlines(keepends=True)
    if not lines or not lines[0].lstrip().startswith("#version"):
        raise ValueError(f"shader {name} must start with a #version line to take defines")
    first = lines[0]
    if version is not None:
        words = first.split()
        if int(version) > int(words[1]):  # only ever raise the version
            first = " ".join(["#version", str(int(version))] + words[2:]) + "\n"
    block = "".join(f"#define {key} {value}\n" for key, value in defines)
    return first + block + "".join(lines[1:])


def _normalise_defines(defines):
    items = []
    for key, value in sorted((defines or {}).items()):
        if not str(key).isidentifier():
            raise ValueError(f"a shader define needs an identifier name, found {key!r}")
        if isinstance(value, bool):
            value = int(value)
        items.append((str(key), str(value)))
    return tuple(items)


def register_includes(ctx):
    """Put every file of :data:`INCLUDES` into ``ctx.includes`` under its file name."""
    for name in INCLUDES:
        ctx.includes[name] = _read(name)


def load_program(ctx, vertex=None, fragment=None, geometry=None, compute=None, defines=None,
                 version=None):
    """The compiled program for these shader files, from the cache when compiled before.

    Parameters
    ----------
    ctx : moderngl.Context
    vertex, fragment, geometry : str, optional
        File names under ``shaders/`` (e.g. ``"silhouette.vert"``) of a render program.
    compute : str, optional
        File name of a compute shader; give it alone.
    defines : dict of str to (str or int or bool), optional
        Preprocessor defines (``{"WRITE_MASK": 1}``); part of the cache key.
    version : int, optional
        Raise every stage's ``#version`` to this (e.g. 450 for ``gl_HelperInvocation``) when
        it is higher; shaders test ``__VERSION__``. Part of the cache key.

    Returns
    -------
    moderngl.Program or moderngl.ComputeShader
        Owned by the cache: do not release it; :func:`release_programs` does.

    Raises
    ------
    FileNotFoundError
        When a shader file does not exist.
    ValueError
        For a bad combination of stages or a bad define name.
    moderngl.Error
        When GLSL compilation or linking fails (the message has the driver's log).
    """
    if compute is not None and (vertex or fragment or geometry):
        raise ValueError("a compute shader cannot be combined with render stages")
    if compute is None and vertex is None:
        raise ValueError("a render program needs at least a vertex shader")
    files = (vertex, fragment, geometry, compute)
    key = (files, _normalise_defines(defines), None if version is None else int(version))
    programs = _cache.setdefault(ctx, {})
    if key not in programs:
        register_includes(ctx)
        sources = {stage: _with_defines(_read(name), key[1], name, key[2])
                   for stage, name in zip(_STAGES, files) if name is not None}
        if compute is not None:
            programs[key] = ctx.compute_shader(sources["compute_shader"])
        else:
            programs[key] = ctx.program(**sources)
    return programs[key]


def release_programs(ctx):
    """Release every cached program of ``ctx`` (call before releasing the context)."""
    for program in _cache.pop(ctx, {}).values():
        program.release()


def cached_program_count(ctx):
    """How many programs are cached for ``ctx`` (for tests)."""
    return len(_cache.get(ctx, {}))
