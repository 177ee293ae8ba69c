"""Where domains are found: cogplan's own, from any working folder, and those of $COGPLAN_DOMAINS first."""

import os
import shutil
from pathlib import Path

import pytest

import cogplan as cogplan_package
from cogplan.alfred.scenes import catalog_path
from cogplan.errors import UsageError
from cogplan.world.scene import domain_folder, domain_folders, domain_roots, domains_root, load_scene


@pytest.fixture(autouse=True)
def elsewhere(tmp_path, monkeypatch):
    """Every test runs in an empty folder far from the checkout, with no COGPLAN_DOMAINS of its own."""
    monkeypatch.delenv("COGPLAN_DOMAINS", raising=False)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    return work


def depot_domains(root: Path) -> Path:
    """A folder of domains holding `depot`: the warehouse domain copied under a new name, its scene `depot`."""
    folder = root / "depot"
    shutil.copytree(domains_root() / "warehouse", folder)
    scene = folder / "scenes" / "warehouse.toml"
    text = scene.read_text().replace('name = "warehouse"', 'name = "depot"').replace('domain = "warehouse"', 'domain = "depot"')
    (folder / "scenes" / "depot.toml").write_text(text)
    scene.unlink()
    return root


def household_override(root: Path) -> Path:
    """A folder of domains holding its own `household`, whose kitchen starts with the red cup on the table."""
    folder = root / "household"
    shutil.copytree(domains_root() / "household", folder)
    kitchen = folder / "scenes" / "kitchen.toml"
    text = kitchen.read_text()
    assert '"(on red_cup counter)"' in text
    kitchen.write_text(text.replace('"(on red_cup counter)"', '"(on red_cup table)"'))
    return root


def test_the_packaged_domains_are_the_packages_own_folder():
    assert domains_root() == Path(cogplan_package.__file__).parent / "domains"
    assert set(domain_folders()) == {"household", "warehouse"}
    assert domain_roots() == [domains_root()]


def test_the_packaged_kitchen_loads_from_another_working_folder(elsewhere):
    kitchen = load_scene("kitchen")
    assert kitchen.path == domains_root() / "household" / "scenes" / "kitchen.toml"
    assert kitchen.domain_path.parent == domain_folder("household") == domains_root() / "household"
    assert "(on red_cup counter)" in kitchen.initial_state.sorted_strings()
    assert catalog_path() == domains_root() / "household" / "alfred.toml"


def test_a_domains_folder_in_the_working_folder_is_not_read(elsewhere):
    depot_domains(elsewhere / "domains")
    with pytest.raises(UsageError, match="no scene named 'depot'; known scenes: hub, kitchen, warehouse$"):
        load_scene("depot")


def test_the_installed_command_plans_from_another_working_folder(cogplan):
    status, out, err = cogplan("plan", "put the red cup on the table", "--json")
    assert status == 0, err
    assert out["plan"] and Path.cwd().name == "work"


def test_cogplan_domains_adds_a_domain_whose_scene_loads(tmp_path, monkeypatch):
    extra = depot_domains(tmp_path / "extra")
    monkeypatch.setenv("COGPLAN_DOMAINS", str(extra))
    depot = load_scene("depot")
    assert depot.path == extra / "depot" / "scenes" / "depot.toml"
    assert depot.domain_path == extra / "depot" / "domain.pddl" and depot.name == "depot"
    assert "blue_crate" in depot.objects
    assert load_scene("kitchen").path == domains_root() / "household" / "scenes" / "kitchen.toml"
    assert list(domain_folders()) == ["depot", "household", "warehouse"]


def test_cogplan_domains_overrides_a_packaged_domain_of_the_same_name(tmp_path, monkeypatch):
    over = household_override(tmp_path / "over")
    monkeypatch.setenv("COGPLAN_DOMAINS", str(over))
    kitchen = load_scene("kitchen")
    assert kitchen.path == over / "household" / "scenes" / "kitchen.toml"
    facts = kitchen.initial_state.sorted_strings()
    assert "(on red_cup table)" in facts and "(on red_cup counter)" not in facts
    assert domain_folder("household") == over / "household"
    assert catalog_path() == over / "household" / "alfred.toml"
    # A scene file outside any scenes/ folder takes the domain it names from the first root that has it.
    loose = tmp_path / "loose.toml"
    loose.write_text((domains_root() / "household" / "scenes" / "kitchen.toml").read_text())
    assert load_scene(loose).domain_path == over / "household" / "domain.pddl"


def test_several_folders_joined_by_pathsep_are_searched_in_order(tmp_path, monkeypatch):
    extra = depot_domains(tmp_path / "extra")
    over = household_override(tmp_path / "over")
    shadow = depot_domains(tmp_path / "shadow")  # a second depot, hidden by the first folder's
    monkeypatch.setenv("COGPLAN_DOMAINS", os.pathsep.join([str(extra), str(over), str(shadow), ""]))
    assert domain_roots() == [extra, over, shadow, domains_root()]
    assert load_scene("depot").path == extra / "depot" / "scenes" / "depot.toml"
    assert load_scene("kitchen").path == over / "household" / "scenes" / "kitchen.toml"
    assert load_scene("warehouse").path == domains_root() / "warehouse" / "scenes" / "warehouse.toml"
    with pytest.raises(UsageError, match="no scene named 'garage'; known scenes: depot, hub, kitchen, warehouse$"):
        load_scene("garage")


def test_a_scene_naming_an_unknown_domain_lists_the_domains_of_every_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("COGPLAN_DOMAINS", str(depot_domains(tmp_path / "extra")))
    loose = tmp_path / "garden.toml"
    loose.write_text('domain = "garden"\n')
    with pytest.raises(UsageError, match="no domain named 'garden'; known domains: depot, household, warehouse"):
        load_scene(loose)
    with pytest.raises(UsageError, match="no domain named 'garden'"):
        domain_folder("garden")


def test_a_missing_cogplan_domains_folder_is_named_in_the_message(tmp_path, monkeypatch, cogplan):
    missing = tmp_path / "no-such-domains"
    monkeypatch.setenv("COGPLAN_DOMAINS", os.pathsep.join([str(depot_domains(tmp_path / "extra")), str(missing)]))
    with pytest.raises(UsageError, match=f"COGPLAN_DOMAINS names '{missing}', which is not a folder"):
        load_scene("kitchen")
    status, _, err = cogplan("plan", "put the red cup on the table")
    assert status == 2 and f"COGPLAN_DOMAINS names '{missing}', which is not a folder" in err
