"""The viewer files read out of py-trees-js's Qt resource module, and the live page's references to them."""

import importlib.util
import re
from pathlib import Path

import pytest

from cogplan.server import assets
from cogplan.server.assets import ViewerUnavailable, viewer_asset, viewer_asset_names

STATIC = Path(assets.__file__).parent / "static"


def _references(html: str) -> list[str]:
    return re.findall(r'(?:src|href)="(js/[^"]+)"', html)


def test_every_file_py_trees_js_own_viewer_loads_is_found():
    folder = Path(importlib.util.find_spec("py_trees_js").submodule_search_locations[0])
    wanted = _references((folder / "viewer" / "html" / "index.html").read_text())
    assert len(wanted) == 9
    assert sorted(wanted) == viewer_asset_names()
    for path in wanted:
        content, media_type = viewer_asset(path)
        assert content and media_type == ("text/css" if path.endswith(".css") else "text/javascript")


def test_the_files_are_the_libraries_themselves():
    script, _ = viewer_asset("js/py_trees-0.6.js")
    assert b"py_trees" in script and b"add_tree_to_cache" in script
    assert viewer_asset("py_trees-0.6.js") == viewer_asset("js/py_trees-0.6.js")  # as mounted below /js/
    assert b"jQuery" in viewer_asset("jointjs/jquery-3.4.1.min.js")[0]


def test_an_unknown_path_is_none():
    assert viewer_asset("js/nothing.js") is None
    assert viewer_asset("") is None
    assert viewer_asset("js/jointjs") is None  # a folder is not a file


def test_the_live_page_loads_only_files_the_viewer_has():
    page = (STATIC / "index.html").read_text()
    wanted = _references(page)
    assert "js/py_trees-0.6.js" in wanted
    assert all(viewer_asset(path) is not None for path in wanted)
    assert 'src="static/app.js"' in page and 'href="static/app.css"' in page


@pytest.fixture
def fresh_cache():
    assets._viewer_files.cache_clear()
    yield
    assets._viewer_files.cache_clear()


def test_an_unreadable_resource_module_is_a_viewer_error(fresh_cache, monkeypatch, tmp_path):
    broken = tmp_path / "resources.py"
    broken.write_text('qt_resource_data = b"\\x00\\x00"\nqt_resource_name = b""\nqt_resource_struct_v2 = b"\\x00"\n')
    monkeypatch.setattr(assets, "_resource_module", lambda: broken)
    with pytest.raises(ViewerUnavailable, match="cannot be read") as raised:
        viewer_asset("js/py_trees-0.6.js")
    assert raised.value.kind == "viewer_unavailable"


def test_code_in_the_resource_module_is_not_run(fresh_cache, monkeypatch, tmp_path):
    sneaky = tmp_path / "resources.py"
    sneaky.write_text('qt_resource_data = open("/etc/hostname").read()\nqt_resource_name = b""\nqt_resource_struct_v2 = b""\n')
    monkeypatch.setattr(assets, "_resource_module", lambda: sneaky)
    with pytest.raises(ViewerUnavailable):
        viewer_asset_names()


def test_a_missing_py_trees_js_says_how_to_install_it(fresh_cache, monkeypatch):
    monkeypatch.setattr(assets.importlib.util, "find_spec", lambda name: None)
    with pytest.raises(ViewerUnavailable, match="pip install py-trees-js"):
        viewer_asset_names()
