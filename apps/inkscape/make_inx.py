#!/usr/bin/env python3
"""Writes the Inkscape extension's menu entries: one .inx file per scriptal of the library, whose
dialog is the scriptal's menu (`deco menu SCRIPTAL --json`) — sliders, checkboxes, drop-downs,
colours and text fields as the studio shows them — plus the run's seed and steps. Every entry
runs opendeco.py with the scriptal's path relative to the library and the values chosen.

Usage: make_inx.py DECO LIBRARY OUT   (run by apps/inkscape/CMakeLists.txt at build time)
"""
import concurrent.futures
import json
import pathlib
import re
import subprocess
import sys
from xml.sax.saxutils import escape, quoteattr

# Folders of the library that get no entry: the API's example pages are for scriptal authors,
# and patterns/ are `deco fill` scriptals, which paint a PNG rather than draw vector art.
SKIPPED_FOLDERS = {"api", "patterns", "shapes"}
SUBMENU_TITLES = {"3d": "3D", "studio": "Tools", "fill": "Fills", "env": "Environments"}
NAMESPACE = "http://www.inkscape.org/namespace/inkscape/extension"
UNBOUNDED = 1e9  # an item without a range (Inkscape's own default range is 0…10)


def humanize(stem):
    return " ".join(word.upper() if word in ("3d", "obj") else word.capitalize() for word in stem.split("-"))


def number(value):
    return repr(float(value)) if isinstance(value, float) else str(value)


def set_names(panels):
    """The --set name of each item: OWNER.NAME for an environment's item or a name two panels declare."""
    seen = {}
    for panel in panels:
        for item in panel["items"]:
            if item["type"] != "divider":
                seen[item["name"]] = seen.get(item["name"], 0) + 1
    names = []
    for panel in panels:
        for item in panel["items"]:
            if item["type"] == "divider":
                continue
            qualified = panel["kind"] == "environment" or seen[item["name"]] > 1
            names.append(f'{panel["owner"]}.{item["name"]}' if qualified else item["name"])
    return names


def color_value(rgb):
    r, g, b = (max(0, min(255, round(float(c) * 255))) for c in rgb)
    return str((r << 24) | (g << 16) | (b << 8) | 0xFF)  # Inkscape's colour parameter: RGBA as an integer


def item_param(index, item):
    """One menu item as an .inx <param>, or None for a kind the dialog cannot show."""
    name, label, kind, value = f"p{index}", quoteattr(item["label"] or item["name"]), item["type"], item.get("value")
    if kind in ("integer", "float"):
        lo, hi = item.get("min", -UNBOUNDED), item.get("max", UNBOUNDED)
        if lo >= hi:  # a [0, 0] range: unbounded (core/menu_item.h)
            lo, hi = -UNBOUNDED, UNBOUNDED
        bounded = hi - lo < UNBOUNDED
        if kind == "integer":  # deco's JSON numbers are doubles; Inkscape's int wants digits
            lo, hi, value = int(lo), int(hi), int(value)
        attrs = f'min="{number(lo)}" max="{number(hi)}"'
        if kind == "float":
            # Inkscape rounds the value to the precision it shows: enough digits for the initial value.
            digits = len(f"{float(value):.6f}".rstrip("0").split(".")[1])
            attrs += f' precision="{min(6, max(digits, item["precision"] if item.get("precision", -1) >= 0 else 2))}"'
        else:
            kind = "int"
        if bounded:
            attrs += ' appearance="full"'
        text = item["label"] or item["name"]
        if item.get("unit"):  # "Angle:" in degrees is "Angle (°):"
            text = text.rstrip(":") + f' ({item["unit"]})' + (":" if text.endswith(":") else "")
        return f'<param name="{name}" type="{kind}" {attrs} gui-text={quoteattr(text)}>{number(value)}</param>'
    if kind == "boolean":
        return f'<param name="{name}" type="bool" gui-text={label}>{"true" if value else "false"}</param>'
    if kind == "choice":
        # Inkscape's default is the first option: the scriptal's choice goes first, the rest in order.
        chosen = int(value) - 1
        order = [chosen] + [i for i in range(len(item["choices"])) if i != chosen]
        options = "".join(f'<option value="{i + 1}">{escape(item["choices"][i])}</option>' for i in order)
        return f'<param name="{name}" type="optiongroup" appearance="combo" gui-text={label}>{options}</param>'
    if kind == "string":
        return f'<param name="{name}" type="string" gui-text={label}>{escape(value)}</param>'
    if kind == "vector":
        return f'<param name="{name}" type="color" appearance="colorbutton" gui-text={label}>{color_value(value)}</param>'
    return None


def description(scriptal):
    """The first sentence of the scriptal's head comment, without its file name: what it makes."""
    words = []
    for line in scriptal.read_text(errors="replace").splitlines():
        text = line.strip()
        if not text.startswith("//") or (words and not text[2:].strip()):
            break
        words += text[2:].split()
    text = " ".join(words)
    if text.startswith(scriptal.name):
        text = text[len(scriptal.name):].lstrip(" —-:")
    sentence = re.split(r"(?<=\.)\s(?=[A-Z])", text, maxsplit=1)[0]  # the first sentence
    return sentence[:1].upper() + sentence[1:]


def inx(relative, menu, about):
    stem = pathlib.PurePosixPath(relative).stem
    folder = pathlib.PurePosixPath(relative).parent.name
    submenu = SUBMENU_TITLES.get(folder, folder.capitalize())
    items, kinds = [], []
    names = iter(set_names(menu["panels"]))
    for panel in menu["panels"]:
        items.append(f'<label appearance="header">{escape(panel["title"] or panel["owner"])}</label>')
        for item in panel["items"]:
            if item["type"] == "divider":
                items.append("<separator/>")
                continue
            set_name = next(names)
            param = item_param(len(kinds), item)
            if param:
                items.append(param)
                kinds.append(f'{set_name} {item["type"]}')
    if menu["exposedGeometry"] and menu["initialObject"]:
        what = "Select a path first, and the scriptal draws a stroke along it; or a closed shape, and it fills it."
    elif menu["exposedGeometry"]:
        what = "Select a shape first: the scriptal fills it."
    elif menu["initialObject"]:
        what = "A brush: select a path first, and the scriptal draws a stroke along it."
    else:
        what = "Draws into the selected object's bounding box, or into the page when nothing is selected."
    menu_page = "\n        ".join(items) if items else "<label>This scriptal has no menu.</label>"
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by apps/inkscape/make_inx.py from what deco menu says of {escape(relative)}. -->
<inkscape-extension xmlns="{NAMESPACE}">
  <name>{escape(humanize(stem))}</name>
  <id>org.opendeco.{escape(relative[:-3].replace("/", "."))}</id>
  <dependency type="executable" location="inx">opendeco.py</dependency>
  <param name="scriptal" type="string" gui-hidden="true">{escape(relative)}</param>
  <param name="items" type="string" gui-hidden="true">{escape(",".join(kinds))}</param>
  <param name="tab" type="notebook">
    <page name="menu" gui-text="Menu">
        <label>{escape(about)}</label>
        <label>{escape(what)}</label>
        {menu_page}
    </page>
    <page name="run" gui-text="Run">
        <param name="steps" type="int" min="0" max="100000" gui-text="Simulation steps (0: as the scriptal says)">0</param>
        <param name="seed" type="int" min="0" max="2147483647" gui-text="Random seed">1</param>
    </page>
  </param>
  <effect needs-live-preview="true">
    <object-type>all</object-type>
    <effects-menu>
      <submenu name="OpenDeco"><submenu name="{escape(submenu)}"/></submenu>
    </effects-menu>
  </effect>
  <script>
    <command location="inx" interpreter="python">opendeco.py</command>
  </script>
</inkscape-extension>
'''


def main():
    deco, library, out = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.inx"):
        old.unlink()
    # FOLDER/NAME.js only: helpers in subfolders (lib/, obj/) are not tools.
    scriptals = [s for s in sorted(library.glob("*/*.js"))
                 if s.parent.name not in SKIPPED_FOLDERS and not s.name.startswith((".", "_"))]

    def write(scriptal):
        relative = scriptal.relative_to(library).as_posix()
        result = subprocess.run([deco, "menu", str(scriptal), "--json"], capture_output=True, text=True)
        if result.returncode != 0:
            return f"make_inx.py: deco menu {scriptal} failed:\n{result.stderr}"
        text = inx(relative, json.loads(result.stdout), description(scriptal))
        (out / ("opendeco-" + relative[:-3].replace("/", "-") + ".inx")).write_text(text)
        return None

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        failures = [f for f in pool.map(write, scriptals) if f]
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()
