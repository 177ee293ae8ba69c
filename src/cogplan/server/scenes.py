"""The scenes a request may ask for: a named scene of the installed domains, a file under the server's
`--scene-dir`, or a scene file's TOML sent in the request. No other file of the server is opened, and no
answer names the folder a scene was read from."""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from pathlib import Path

from cogplan.errors import UsageError
from cogplan.world import Scene
from cogplan.world.scene import domain_folders, scene_from_tables

MAX_SCENE_TOML_BYTES = 256 * 1024  # a scene file is a few kilobytes; the kitchen is 8
TOML_SCENE_PATH = Path("scene.toml")  # what a sent scene is read as: in no domain's folder, so it names its domain


def named_scenes() -> dict[str, Path]:
    """Every named scene of the installed domains, by name, as `resolve_scene_path` finds them (first domain first)."""
    found: dict[str, Path] = {}
    for folder in domain_folders().values():
        for path in sorted(folder.glob("scenes/*.toml")):
            found.setdefault(path.stem, path)
    return found


@dataclass(frozen=True)
class SceneRules:
    """Which scenes a request may name: the named ones, and with a `scene_dir` the .toml files under it."""

    scene_dir: Path | None = None

    def is_named(self, scene: str) -> bool:
        """Whether `scene` is a named scene of the installed domains (not a file of the scene folder)."""
        return scene in named_scenes()

    def path_of(self, scene: str) -> Path:
        """The file of the scene a request names; a UsageError listing the scenes there are, for anything else."""
        named = named_scenes()
        if scene in named:
            return named[scene]
        if self.scene_dir is None:
            known = sorted(named)
            if "/" in scene or "\\" in scene or scene.endswith(".toml"):
                raise UsageError(f"this server opens no file a request names: ask for a named scene "
                                 f"({', '.join(known)}), or send the scene file's content as scene_toml "
                                 "(a server started with --scene-dir DIR also takes the files under DIR)", known)
            raise UsageError(f"no scene named {scene!r}; known scenes: {', '.join(known) or 'none'} "
                             "(or send a scene file's content as scene_toml)", known)
        return self._under_scene_dir(scene, named)

    def _under_scene_dir(self, scene: str, named: dict[str, Path]) -> Path:
        root = Path(os.path.realpath(self.scene_dir))
        given = Path(scene)
        real = Path(os.path.realpath(given if given.is_absolute() else root / given))
        if not real.is_relative_to(root):
            raise UsageError(f"scene {scene!r} is not under the server's scene folder (--scene-dir): a path may "
                             "not leave it, by '..' or by a symbolic link")
        if real.suffix != ".toml" or not real.is_file():
            known = sorted(named) + self.files()
            raise UsageError(f"no scene {scene!r}: not a named scene, nor a .toml file in the server's scene folder; "
                             f"known scenes: {', '.join(known)}", known)
        return real

    def files(self) -> list[str]:
        """The scene files under the scene folder, as a request names them (relative to it)."""
        if self.scene_dir is None:
            return []
        root = Path(os.path.realpath(self.scene_dir))
        return sorted(str(path.relative_to(root)) for path in root.rglob("*.toml")
                      if path.is_file() and Path(os.path.realpath(path)).is_relative_to(root))

    def load(self, scene: str) -> Scene:
        """The scene a request names, read now; its errors name the scene as the request did, not its folder."""
        path = self.path_of(scene)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise UsageError(f"scene {scene!r} cannot be read: {getattr(exc, 'strerror', None) or exc}") from None
        return _scene_from_text(text, path, f"scene {scene!r}")


def scene_from_toml(text: str) -> Scene:
    """A scene from a scene file's content sent in a request, checked as a scene file is read; it names its
    domain, one of the installed domains."""
    if len(text.encode("utf-8")) > MAX_SCENE_TOML_BYTES:
        raise UsageError(f"scene_toml is over the limit of {MAX_SCENE_TOML_BYTES} bytes")
    return _scene_from_text(text, TOML_SCENE_PATH, "scene_toml", domain_named=True)


def _scene_from_text(text: str, path: Path, shown: str, domain_named: bool = False) -> Scene:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"{shown} is not TOML: {exc}") from None
    domain, installed = data.get("domain"), domain_folders()
    if domain_named and domain is not None and (not isinstance(domain, str) or domain not in installed):
        raise UsageError(f"{shown} names domain {domain!r}, which is not installed; known domains: "
                         f"{', '.join(installed)}")
    try:
        return scene_from_tables(path, data)
    except (KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"{shown} is malformed: {exc}") from None
