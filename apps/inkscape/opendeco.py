#!/usr/bin/env python3
"""OpenDeco for Inkscape: runs a scriptal of the library with `deco run` and puts what it draws
into the current document as a group (Inkscape 1.2's inkex). Each menu entry (an .inx file
written by make_inx.py) names its scriptal and lists its menu items; the dialog's values go to
`deco run --set NAME=VALUE`. What is drawn where depends on the selection and the scriptal:

- a scriptal that takes a shape (Engine.exposeGeometry) fills the selected shape: the shape goes
  to `deco run --boundary` in document coordinates, and the result is drawn over it, in place;
- a brush (Engine.setInitialObject) draws a stroke along the selected path: the path becomes a
  recorded drag (`deco run --events`) through the scriptal's window fitted to the page;
- any other draws its scene fitted into the selected object's bounding box, or into the page.

deco is looked for beside this file's install folder (<prefix>/share/inkscape/extensions/opendeco
→ <prefix>/bin/deco), then on PATH; DECO=/path/to/deco overrides both.
"""
import json
import os
import pathlib
import re
import shutil
import subprocess
import tempfile

import inkex
import inkex.bezier
from inkex import Group, Transform

HERE = pathlib.Path(__file__).resolve().parent
PREFIX = HERE.parents[3] if len(HERE.parents) > 3 else HERE
PIXELS = 1000.0  # the longer side of the picture deco draws (line widths are in its pixels)
BRUSH_STEPS = 1  # simulation steps after each pointer event of a brushed path
BRUSH_SAMPLES = 2.0  # pointer events per scene unit along a brushed path


def find_deco():
    for candidate in (os.environ.get("DECO"), str(PREFIX / "bin" / "deco"), shutil.which("deco")):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    raise inkex.AbortExtension("OpenDeco: deco not found (looked in %s and on PATH; set DECO=/path/to/deco)" % (PREFIX / "bin"))


def find_library(deco):
    """The scriptal library installed with deco (share/opendeco/scriptals), or a build tree's."""
    prefix = pathlib.Path(deco).resolve().parent.parent
    for candidate in (prefix / "share" / "opendeco" / "scriptals", prefix / "scriptals"):
        if candidate.is_dir():
            return candidate
    raise inkex.AbortExtension("OpenDeco: no scriptal library beside %s" % deco)


def deco(args):
    """deco's output; its error message, naming what is wrong, ends the extension."""
    result = subprocess.run([find_deco()] + args, capture_output=True, text=True)
    if result.returncode != 0:
        raise inkex.AbortExtension("OpenDeco: deco %s\n%s" % (" ".join(args[:2]), result.stderr.strip()))
    return result.stdout


def uniquely_named(svg_text, prefix):
    """The SVG's ids (and what refers to them) prefixed, so that they cannot clash with the document's."""
    svg_text = re.sub(r'\bid="([^"]+)"', lambda m: 'id="%s%s"' % (prefix, m.group(1)), svg_text)
    svg_text = re.sub(r'href="#([^"]+)"', lambda m: 'href="#%s%s"' % (prefix, m.group(1)), svg_text)
    return re.sub(r"url\(#([^)]+)\)", lambda m: "url(#%s%s)" % (prefix, m.group(1)), svg_text)


class OpenDeco(inkex.EffectExtension):
    def add_arguments(self, pars):
        pars.add_argument("--scriptal", help="the scriptal, relative to the library")
        pars.add_argument("--items", default="", help="the menu items: 'NAME TYPE' for p0, p1, …, comma-separated")
        pars.add_argument("--tab")
        pars.add_argument("--steps", type=int, default=0)
        pars.add_argument("--seed", type=int, default=1)
        for index in range(256):
            pars.add_argument("--p%d" % index)

    def sets(self):
        out = []
        for index, item in enumerate(filter(None, self.options.items.split(","))):
            name, kind = item.rsplit(" ", 1)
            value = getattr(self.options, "p%d" % index)
            if value is None:
                continue
            if kind == "vector":  # Inkscape's colour: RGBA as an unsigned integer (or #rrggbbaa)
                value = value[:7] if value.startswith("#") else "#%06x" % ((int(value) & 0xFFFFFFFF) >> 8)
            out += ["--set", "%s=%s" % (name, value)]
        return out

    def effect(self):
        library = find_library(find_deco())
        scriptal = library / self.options.scriptal
        if not scriptal.is_file():
            raise inkex.AbortExtension("OpenDeco: %s: not in the library %s" % (self.options.scriptal, library))
        with tempfile.TemporaryDirectory(prefix="opendeco-") as work:
            work = pathlib.Path(work)
            menu = json.loads(deco(["menu", str(scriptal), "--json"]))
            args = ["run", str(scriptal), "-o", str(work / "out.svg"), "-q", "--seed", str(self.options.seed)]
            args += self.sets()
            selected = [e for e in self.svg.selection.values() if isinstance(e, inkex.ShapeElement)]
            path = next((e for e in selected if not isinstance(e, Group)), None)
            # A brush's exposed geometries may be its symbols (scriptals/tools): a scriptal with
            # both is a brush along an open path and a fill of a closed shape.
            filling = bool(menu["exposedGeometry"]) and path is not None and \
                not (menu["initialObject"] and self.is_open_path(path))
            if filling:
                placement = self.fill(path, work, args)
            elif menu["initialObject"] and path is not None:
                placement = self.brush(path, menu, work, args)
            else:
                placement = self.fit(selected, args)
            if self.options.steps > 0 and "--events" not in args:
                args += ["--steps", str(self.options.steps)]
            deco(args)
            self.insert(work / "out.svg", placement, menu, path if filling else None)

    @staticmethod
    def is_open_path(element):
        """A path element none of whose subpaths is closed (a stroke to brush along)."""
        return isinstance(element, inkex.PathElement) and \
            not any(segment.letter in "Zz" for segment in element.path)

    def document_path(self, element):
        """The element's outline in document (root) coordinates."""
        return element.path.to_absolute().transform(element.composed_transform())

    def picture(self, box):
        """(k, width, height): k pixels a document unit, so that the longer side of box is PIXELS."""
        k = PIXELS / max(box.width, box.height, 1e-9)
        return k, max(1, round(box.width * k)), max(1, round(box.height * k))

    def fill(self, element, work, args):
        outline = self.document_path(element)
        box = outline.bounding_box()
        (work / "boundary.svg").write_text(
            '<svg xmlns="http://www.w3.org/2000/svg"><path d="%s"/></svg>' % outline)
        k, w, h = self.picture(box)
        # The picture shows exactly the shape's box, y down as in the document.
        args += ["--boundary", str(work / "boundary.svg"), "--y-down", "--size", "%dx%d" % (w, h),
                 "--window", "%r,%r,%r,%r" % (box.left, box.top, box.left + w / k, box.top + h / k)]
        return Transform(translate=(box.left, box.top)) @ Transform(scale=1 / k)

    def brush(self, element, menu, work, args):
        """The path as a pointer drag through the scriptal's window fitted to the page."""
        page = self.page_box()
        x0, y0, x1, y1 = menu["sceneBBox"] or (0, 0, page.width, page.height)
        down = menu["sceneYDown"]
        s = min((x1 - x0) / page.width, (y1 - y0) / page.height)  # scene units a document unit
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2

        def scene(p):
            x = cx + (p[0] - page.center.x) * s
            y = cy + (p[1] - page.center.y) * s if down else cy - (p[1] - page.center.y) * s
            return x, y

        curves = self.document_path(element).to_superpath()
        inkex.bezier.cspsubdiv(curves, 0.2 / (PIXELS / max(page.width, page.height)))  # flat to a fifth of a pixel
        points = [scene(node[1]) for sub in curves for node in sub]
        # Sample the path evenly so that the brush sees a steady drag.
        events, last = [], None
        for p in points:
            if last is not None:
                n = max(1, int(((p[0] - last[0]) ** 2 + (p[1] - last[1]) ** 2) ** 0.5 * BRUSH_SAMPLES))
                for i in range(1, n + 1):
                    t = i / n
                    q = (last[0] + (p[0] - last[0]) * t, last[1] + (p[1] - last[1]) * t)
                    events.append({"type": "pointermove", "x": q[0], "y": q[1], "steps": BRUSH_STEPS})
            else:
                events.append({"type": "pointerdown", "x": p[0], "y": p[1], "steps": BRUSH_STEPS})
            last = p
        events.append({"type": "pointerup", "x": last[0], "y": last[1], "steps": max(self.options.steps, 60)})
        (work / "stroke.json").write_text(json.dumps({"deco-events": 1, "seed": self.options.seed, "events": events}))
        k, w, h = self.picture(page)
        window = (cx - page.width * s / 2, cy - page.height * s / 2, cx + page.width * s / 2, cy + page.height * s / 2)
        args += ["--events", str(work / "stroke.json"), "--size", "%dx%d" % (w, h), "--window", "%r,%r,%r,%r" % window]
        return Transform(translate=(page.left, page.top)) @ Transform(scale=1 / k)

    def page_box(self):
        """The page in user units (the viewBox, with its origin)."""
        x, y, width, height = self.svg.get_viewbox()
        if width > 0 and height > 0:
            return inkex.BoundingBox((x, x + width), (y, y + height))
        return self.svg.get_page_bbox()

    def fit(self, selected, args):
        """The scene fitted into the selection's bounding box, else into the page."""
        box = None
        for element in selected:
            b = element.bounding_box(element.getparent().composed_transform() if element.getparent() is not None else None)
            box = b if box is None else box + b
        box = box or self.page_box()
        k, w, h = self.picture(box)
        args += ["--size", "%dx%d" % (w, h)]
        return Transform(translate=(box.left, box.top)) @ Transform(scale=1 / k)

    def insert(self, output, placement, menu, filled):
        layer = self.svg.get_current_layer()
        prefix = self.svg.get_unique_id("deco") + "-"
        picture = inkex.load_svg(uniquely_named(output.read_text(), prefix).encode()).getroot()
        if not any(child.TAG not in ("defs", "metadata", "title") for child in picture):
            hint = ("select a path to brush along" if menu["initialObject"] else
                    "select a shape to fill" if menu["exposedGeometry"] else "try more steps")
            raise inkex.AbortExtension("OpenDeco: %s drew nothing: %s" % (menu["title"].split(" ")[0], hint))
        group = Group()
        group.set("id", prefix + "group")
        group.label = "OpenDeco: " + menu["title"]
        group.transform = -layer.composed_transform() @ placement
        for child in list(picture):
            if child.TAG in ("metadata", "title"):
                continue
            group.append(child)
        if filled is not None:  # over the shape it fills
            filled.addnext(group) if filled.getparent() is layer else layer.append(group)
        else:
            layer.append(group)


if __name__ == "__main__":
    OpenDeco().run()
