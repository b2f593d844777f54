"""Reading and writing files: atomic writes, JSON, and the YAML reader (the only YAML parser of the package).

Every file is written atomically (a temporary file in the same folder, then ``os.replace``), so an interrupted
write leaves either the previous file or the new one, never half of one.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import re
import secrets
import shutil
import stat
import tempfile
from pathlib import Path
from typing import Any

import yaml

from auvbench.core import limits
from auvbench.core.errors import AuvbenchError, ConfigError, UsageError


class WriteError(AuvbenchError):
    """A file or folder could not be written (full disk, read-only folder): a fault, not a mistake."""

    exit_code = 1


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write bytes to path through a temporary file in the same folder and an atomic rename.

    The temporary file is created with the default permissions (the umask applies), unlike mkstemp's 0600.
    """
    path = Path(path)
    check_confined(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(tmp, "xb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise WriteError(f"cannot write {path}: {exc.strerror or exc}") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    """Write text (UTF-8) to path atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


def write_json(path: Path, obj: Any) -> None:
    """Write an object as indented JSON (no NaN or infinity: they are not JSON), atomically."""
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=False, allow_nan=False) + "\n")


# --------------------------------------------------------------------------------------------- YAML


#: libyaml's parser under PyYAML's safe constructor when PyYAML was built with it (its wheels are): it reads
#: the bundled files ~7x faster than the pure-Python parser, which a run's start paid ~0.2 s for.
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class YamlLoader(_SafeLoader):
    """PyYAML's safe loader that also reads 1e-3 as a number (YAML 1.1 alone would read it as a string) and
    refuses duplicate keys."""

    def construct_mapping(self, node, deep=False):
        """A mapping, refusing a key given twice (YAML would silently keep the last one)."""
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge" or not isinstance(key_node, yaml.ScalarNode):
                    continue
                if key_node.value in seen:
                    raise yaml.constructor.ConstructorError(
                        None, None, f"duplicate key {key_node.value!r}", key_node.start_mark
                    )
                seen.add(key_node.value)
        return super().construct_mapping(node, deep=deep)


YamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _check_structure(text: str, name: str) -> None:
    """Refuse, before building anything, nesting deeper than the limit and aliases that expand past it.

    One pass over the parser's events (which is not recursive): the depth, and the number of nodes the
    document has once every alias is expanded (an anchor's size is known when its collection ends).
    """
    depth_limit, node_limit = limits.value("YAML_DEPTH"), limits.value("YAML_NODES")
    sizes: dict[str, int] = {}
    stack: list[list] = [[0, None]]  # per open collection: [expanded size so far, its anchor]
    for event in yaml.parse(text, Loader=YamlLoader):
        if isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            stack.append([1, event.anchor])
            if len(stack) - 1 > depth_limit:
                raise ConfigError(
                    f"{name}: nested more than {depth_limit:.0f} levels deep (line {event.start_mark.line + 1}); "
                    "set AUVBENCH_MAX_YAML_DEPTH to lift the limit"
                )
            continue
        if isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            size, anchor = stack.pop()
            if anchor:
                sizes[anchor] = size
        elif isinstance(event, yaml.ScalarEvent):
            size = 1
            if event.anchor:
                sizes[event.anchor] = 1
        elif isinstance(event, yaml.AliasEvent):
            size = sizes.get(event.anchor, 1)
        else:
            continue
        stack[-1][0] += size
        if stack[-1][0] > node_limit or sum(s for s, _ in stack) > node_limit:
            raise ConfigError(
                f"{name}: its YAML aliases expand to more than {node_limit:.0f} nodes; "
                "set AUVBENCH_MAX_YAML_NODES to lift the limit"
            )


def _yaml_error(name: str, exc: yaml.YAMLError) -> ConfigError:
    mark = getattr(exc, "problem_mark", None)
    where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return ConfigError(f"{name}: not valid YAML{where}: {problem}")


def _kind(mode: int) -> str:
    """What a file that is not a regular file is, as a message says it."""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a named pipe (FIFO)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bytes(path: Path, limit: str = "FILE_MB", error: type[AuvbenchError] = ConfigError) -> bytes:
    """An input file's bytes, read within bounds: a regular file only (never a FIFO, device or folder, which
    could block or never end), and at most the MB of limit ``limit`` (FILE_MB for an input, RESULT_MB for a
    stored result) counted while reading, not taken from st_size (which a device or a growing file does not
    tell truly).

    Every problem is one line of ``error`` naming the file.
    """
    path = Path(path)
    mb = limits.value(limit)
    cap = int(min(mb * 1e6, 2**62)) + 1
    try:
        mode = os.stat(path).st_mode
        if not stat.S_ISREG(mode):
            raise error(f"{path}: expected a regular file, got {_kind(mode)}")
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        try:
            if not stat.S_ISREG(os.fstat(fd).st_mode):  # replaced between the two looks
                raise error(f"{path}: expected a regular file, got {_kind(os.fstat(fd).st_mode)}")
            with os.fdopen(fd, "rb", closefd=False) as fh:
                raw = fh.read(cap)
        finally:
            os.close(fd)
    except FileNotFoundError:
        raise error(f"{path}: cannot read: no such file") from None
    except OSError as exc:
        raise error(f"{path}: cannot read: {exc.strerror or exc}") from None
    if len(raw) >= cap:
        where = limits.LIMITS[limit].what.removeprefix("MB ")
        raise limits.LimitError(
            f"{path}: more than {mb:.4g} MB ({where}), the limit; set AUVBENCH_MAX_{limit} to lift it"
        )
    return raw


def read_text(path: Path, limit: str = "FILE_MB", error: type[AuvbenchError] = ConfigError) -> str:
    """An input file's text: a regular file within the size limit, UTF-8 (the first bad byte is named with
    its offset)."""
    raw = read_bytes(path, limit, error)
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(f"{Path(path)}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset {exc.start})") from None


def read_yaml(path: Path) -> Any:
    """Parse one YAML file safely and within bounds; every problem becomes a one-line ConfigError."""
    path = Path(path)
    text = read_text(path)
    try:
        _check_structure(text, path.name)
        return yaml.load(text, Loader=YamlLoader)  # noqa: S506 - YamlLoader is a SafeLoader
    except yaml.YAMLError as exc:
        raise _yaml_error(path.name, exc) from None
    except RecursionError:
        raise ConfigError(f"{path.name}: nested too deeply to read") from None


def parse_yaml_value(text: str) -> Any:
    """A `--set` value, read as YAML (so 2, 0.5, true, [1, 2] and 'sign' all mean what they look like)."""
    try:
        _check_structure(text, "--set")
        return yaml.load(text, Loader=YamlLoader)  # noqa: S506
    except (yaml.YAMLError, RecursionError):
        return text


def dump_yaml(doc: Any) -> str:
    """YAML text of plain data, keys in their given order (used to write method files)."""
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)


def canonical_hash(*objs: Any) -> str:
    """sha256 of the canonical JSON of plain data (sorted keys, no spaces): what a result is traced back to."""
    text = json.dumps(objs, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


# --------------------------------------------------------------------------------- names and folders

#: A name that becomes a file or folder name: letters, digits, '.', '_', '-', starting with a letter or digit.
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*")


#: The longest name that becomes a path component (a folder holds '<name>.<suffix>' files and temporaries
#: beside them within the file system's 255 bytes).
MAX_NAME = 128


def is_identifier(name: object) -> bool:
    """Whether a name may become a path component (NAME_PATTERN, at most MAX_NAME characters, not '.' or '..')."""
    return (
        isinstance(name, str)
        and len(name) <= MAX_NAME
        and bool(NAME_PATTERN.fullmatch(name))
        and name not in (".", "..")
    )


IDENTIFIER = f"an identifier ([A-Za-z0-9][A-Za-z0-9._-]*, at most {MAX_NAME} characters, not '.' or '..')"


def inside(root: Path, *parts: str) -> Path:
    """root / parts, refused unless it lies inside root once links are resolved (nothing escapes --out)."""
    path = Path(root).joinpath(*parts)
    base = Path(root).resolve()
    if not path.resolve().is_relative_to(base):
        raise WriteError(f"{path}: refusing to write outside {root}")
    return path


#: The folder every write of the running command must stay in (set by confine(), None outside a command).
_CONFINED: Path | None = None


def confine(out: Path | None) -> None:
    """From now on (until confine(None)), refuse any write whose path leads outside ``out`` once links are
    resolved: the last guard behind the checks a command makes before any work (check_destination)."""
    global _CONFINED
    _CONFINED = None if out is None else Path(out).resolve()


def check_confined(path: Path) -> None:
    """Refuse a write to ``path`` outside the confined folder (a link inside --out leading elsewhere)."""
    if _CONFINED is not None and not Path(path).resolve().is_relative_to(_CONFINED):
        raise WriteError(f"{path}: refusing to write outside {_CONFINED} (a link leads elsewhere)")


def name_length_problem(path: Path) -> str | None:
    """Why the file system cannot hold ``path`` (a component past MAX_COMPONENT bytes, the whole past
    MAX_PATH), or None."""
    raw = os.fsencode(os.path.abspath(path))
    for part in raw.split(b"/"):
        if len(part) > MAX_COMPONENT:
            return f"a name of {len(part)} bytes, longer than the {MAX_COMPONENT} a result file may have"
    if len(raw) > MAX_PATH:
        return f"a path of {len(raw)} bytes, longer than the {MAX_PATH} allowed"
    return None


def check_name_length(path: Path, option: str = "--out") -> None:
    """A path the file system can hold (name_length_problem), checked before any work; a UsageError if not."""
    problem = name_length_problem(path)
    if problem:
        shown = str(path) if len(str(path)) <= 100 else f"{str(path)[:80]}..."
        raise UsageError(f"{option} {shown}: {problem}")


#: A file name's bytes at most (255 on every common file system, less what a temporary adds: '.', '.<pid>.<hex>.tmp').
MAX_COMPONENT = 255 - 32
MAX_PATH = 4000


def check_writes(out: Path, writes: tuple[str, ...] = (), option: str = "--out") -> None:
    """Every place a command will write under ``out`` (relative paths), checked before any work: each
    component that exists is not a link leading outside ``out``, and the names fit the file system."""
    out = Path(out)
    base = out.resolve()
    for rel in writes:
        path = out / rel
        check_name_length(path, option)
        if not path.resolve().is_relative_to(base):
            raise UsageError(f"{option} {out}: {rel} leads outside it (a link to {path.resolve()}); refusing to write")


def check_destination(out: Path, option: str = "--out", writes: tuple[str, ...] = ()) -> None:
    """A folder results can be written to, checked before any work: not a file or device, writable, every
    place the command writes (``writes``, relative to it) inside it and with names the file system can hold.
    Then every write of the command is confined to it (confine).

    Nothing is left behind: the probe is a temporary folder, removed at once, in the nearest existing folder.
    """
    out = Path(out)
    check_name_length(out, option)
    check_writes(out, writes, option)
    if out.exists() and not out.is_dir():
        kind = "a file" if out.is_file() else "not a folder (a device or special file)"
        raise UsageError(f"{option} {out}: expected a folder, got {kind}")
    anchor = out
    while not anchor.exists():
        anchor = anchor.parent
    if not anchor.is_dir():
        raise UsageError(f"{option} {out}: cannot create it: {anchor} is not a folder")
    try:
        probe = Path(tempfile.mkdtemp(prefix=".auvbench-probe-", dir=anchor))
        probe.rmdir()
    except OSError as exc:
        raise UsageError(f"{option} {out}: cannot write there ({exc.strerror or exc})") from None
    confine(out)


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux renameat2 RENAME_EXCHANGE); False where the system cannot."""
    import ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    if renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):
        return False
    raise WriteError(f"cannot replace {b}: {os.strerror(err)}")


def replace_folder(new: Path, target: Path) -> None:
    """Make ``new`` (a finished folder) take the place of ``target`` as a unit; the old one is removed.

    A reader sees the old folder or the new one: the two are exchanged in one step where the system allows
    (else renamed aside first, a window in which neither is there, never a mix of the two).
    """
    new, target = Path(new), Path(target)
    check_confined(target)
    try:
        if not target.exists():
            os.rename(new, target)
            return
        if _exchange(new, target):
            shutil.rmtree(new, ignore_errors=True)  # `new` now holds the old folder
            return
        aside = target.with_name(f".{target.name}.old-{os.getpid()}-{secrets.token_hex(4)}")
        os.rename(target, aside)
        os.rename(new, target)
        shutil.rmtree(aside, ignore_errors=True)
    except OSError as exc:
        raise WriteError(f"cannot replace {target}: {exc.strerror or exc}") from None


_TEMPORARY = re.compile(r"^\..+\.(?:tmp|old)-(\d+)-[0-9a-f]+$|^\..+\.(\d+)\.[0-9a-f]+\.tmp$")


def _alive(pid: int) -> bool:
    """Whether a process of that id runs (a pid past what the system can number is none)."""
    if not 0 < pid < 2**31:
        return False
    try:
        os.kill(pid, 0)
    except (ProcessLookupError, OverflowError):
        return False
    except PermissionError:
        return True
    return pid != 0


def remove_stale_temporaries(folder: Path) -> None:
    """Remove what an interrupted write left in a folder (temporaries of processes no longer running)."""
    try:
        entries = list(Path(folder).iterdir())
    except OSError:
        return
    for path in entries:
        m = _TEMPORARY.match(path.name)
        if not m or _alive(int(m.group(1) or m.group(2))):
            continue
        if path.is_dir():
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
