"""The Inkscape extension (apps/inkscape) as Inkscape 1.2 runs it: installed into a temporary
prefix with `cmake --install`, every menu entry checked against Inkscape's own .inx schema, and
opendeco.py run with inkex on a test document the way Inkscape calls an effect (the options of
the .inx, --id for the selection, the document on the command line, the result on stdout).
Asserts the generated group is in the document, in the right place, with what the scriptal drew.

Usage: python3 extension_test.py BUILD SOURCE [OUT]   (ctest inkscape.extension; exit 77 without Inkscape)
Inkscape 1.2 cannot run an extension from the command line (`inkscape --actions` knows no
extension actions without its GUI), so the script is run directly, with Inkscape's inkex.
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

INKSCAPE_EXTENSIONS = pathlib.Path("/usr/share/inkscape/extensions")
BUILD, SOURCE = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
OUT = pathlib.Path(sys.argv[3]) if len(sys.argv) > 3 else None
sys.dont_write_bytecode = True  # importing make_inx leaves no __pycache__ in the source tree
sys.path.insert(0, str(INKSCAPE_EXTENSIONS))
try:
    import inkex  # noqa: E402
except ImportError:
    print("inkscape.extension: skipped: no inkex (apt-get install inkscape python3-lxml)")
    sys.exit(77)

SVG = "http://www.w3.org/2000/svg"
INX = "{http://www.inkscape.org/namespace/inkscape/extension}"

# A4 in millimetres, as Inkscape's default template, with a layer that is moved: the extension
# must undo the layer's transform.
DOCUMENT = """<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
     xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
     width="210mm" height="297mm" viewBox="0 0 210 297">
  <sodipodi:namedview id="namedview1" inkscape:current-layer="layer1"/>
  <g id="layer1" inkscape:groupmode="layer" inkscape:label="Layer 1" transform="translate(5,7)">
    <ellipse id="blob" cx="95" cy="100" rx="80" ry="50" fill="#e8f0d8"/>
    <path id="stroke" d="M 20 250 C 60 200 120 280 180 220" fill="none" stroke="#000"/>
  </g>
</svg>"""


class Extension(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.TemporaryDirectory(prefix="deco-inkscape-")
        cls.prefix = pathlib.Path(cls.work.name) / "prefix"
        subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(cls.prefix)], check=True, capture_output=True)
        cls.folder = cls.prefix / "share" / "inkscape" / "extensions" / "opendeco"
        cls.document = pathlib.Path(cls.work.name) / "drawing.svg"
        cls.document.write_text(DOCUMENT)

    @classmethod
    def tearDownClass(cls):
        cls.work.cleanup()

    def defaults(self, entry):
        """The options Inkscape passes for an .inx's parameters left at their defaults."""
        args = []
        for param in ET.parse(self.folder / entry).iter(INX + "param"):
            if param.get("type") == "notebook":
                args.append("--%s=%s" % (param.get("name"), param.find(INX + "page").get("name")))
                continue
            value = param.find(INX + "option").get("value") if param.get("type") == "optiongroup" else (param.text or "")
            args.append("--%s=%s" % (param.get("name"), value))
        return args

    def run_extension(self, entry, selected=(), extra=(), name="out"):
        args = [sys.executable, str(self.folder / "opendeco.py")] + self.defaults(entry) + list(extra)
        args += ["--id=%s" % s for s in selected] + [str(self.document)]
        env = dict(os.environ, PYTHONPATH=str(INKSCAPE_EXTENSIONS))
        env.pop("DECO", None)
        result = subprocess.run(args, capture_output=True, env=env, cwd=self.work.name)
        if OUT and result.returncode == 0:
            OUT.mkdir(parents=True, exist_ok=True)
            (OUT / (name + ".svg")).write_bytes(result.stdout)
        return result

    def generated(self, result):
        self.assertEqual(result.returncode, 0, result.stderr.decode())
        document = inkex.load_svg(result.stdout).getroot()
        groups = [g for g in document.iter("{%s}g" % SVG) if (g.get("id") or "").endswith("-group")]
        self.assertEqual(len(groups), 1, "one generated group")
        group = groups[0]
        self.assertTrue(group.label.startswith("OpenDeco: "), group.label)
        self.assertEqual(group.getparent().get("id"), "layer1", "in the current layer")
        drawn = [e for e in group.iter() if e.TAG in ("path", "circle", "ellipse", "polygon", "polyline", "line", "use")]
        self.assertGreater(len(drawn), 10, "what the scriptal drew")
        return document, group

    def test_every_entry_is_valid_for_inkscape(self):
        entries = sorted(self.folder.glob("*.inx"))
        self.assertGreater(len(entries), 5)
        self.assertValid(entries)

    def test_a_scriptals_menu_is_its_dialog(self):
        # api/menus.js has an item of every kind (it gets no menu entry: the generator is run on it here).
        sys.path.insert(0, str(SOURCE / "apps" / "inkscape"))
        import make_inx
        scriptal = SOURCE / "scriptals" / "api" / "menus.js"
        menu = json.loads(subprocess.run([str(self.prefix / "bin" / "deco"), "menu", str(scriptal), "--json"],
                                         check=True, capture_output=True).stdout)
        entry = pathlib.Path(self.work.name) / "menus.inx"
        entry.write_text(make_inx.inx("api/menus.js", menu, make_inx.description(scriptal)))
        self.assertValid([entry])
        params = {p.get("gui-text"): p for p in ET.parse(entry).iter(INX + "param")}
        self.assertEqual(params["Branch angle (°):"].get("type"), "int")
        self.assertEqual((params["Branch angle (°):"].get("min"), params["Branch angle (°):"].get("max")), ("-180", "180"))
        self.assertEqual(params["Branch angle (°):"].text, "25")
        self.assertEqual(params["Pattern scale (×):"].get("appearance"), "full", "a slider")
        self.assertEqual(params["Colour:"].get("type"), "color")
        self.assertEqual(params["Show joints"].get("type"), "bool")
        self.assertEqual(params["Turtle path (L, R, S):"].text, "SLLSRRSLLSRRSLLS")
        leaf = params["Leaf shape:"]
        self.assertEqual([(o.get("value"), o.text) for o in leaf.iter(INX + "option")],
                         [("3", "Star"), ("1", "None"), ("2", "Round")], "the initial choice first (Inkscape's default)")
        items = self.items(entry)
        self.assertIn("vcolor vector", items)
        self.assertIn("flength float", items)

    def assertValid(self, entries):
        schema = INKSCAPE_EXTENSIONS / "inkscape.extension.rng"
        result = subprocess.run(["xmllint", "--noout", "--relaxng", str(schema)] + [str(e) for e in entries],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_fills_the_selected_shape_in_place(self):
        document, group = self.generated(self.run_extension("opendeco-fill-flower-fill.inx", ["blob"], name="fill"))
        shape = document.getElementById("blob").bounding_box(document.getElementById("layer1").composed_transform())
        box = group.bounding_box(group.getparent().composed_transform())
        # Inside the ellipse's box (flowers overhang its outline a little), and filling most of it.
        self.assertGreater(box.left, shape.left - 8)
        self.assertLess(box.right, shape.right + 8)
        self.assertGreater(box.top, shape.top - 8)
        self.assertLess(box.bottom, shape.bottom + 8)
        self.assertGreater(box.width, 0.7 * shape.width)
        self.assertGreater(box.height, 0.7 * shape.height)
        self.assertEqual(group.getprevious().get("id"), "blob", "drawn over the shape it fills")

    def test_draws_into_the_page(self):
        document, group = self.generated(self.run_extension("opendeco-paper-tree.inx", name="page"))
        box = group.bounding_box(group.getparent().composed_transform())
        self.assertGreater(box.left, -0.01)
        self.assertLess(box.right, 210.01)
        self.assertGreater(box.top, -0.01)
        self.assertLess(box.bottom, 297.01)
        self.assertGreater(box.width, 100, "fitted to the page")

    def test_menu_values_go_to_the_scriptal(self):
        entry = "opendeco-paper-wong.inx"  # EnvironmentBiggestCircle's menu: p0 is minRadius (default 6)
        self.assertTrue(self.items(entry)[0].startswith("EnvironmentBiggestCircle.minRadius "))
        default, coarse = self.run_extension(entry), self.run_extension(entry, extra=["--p0=40"])
        self.generated(default)
        self.generated(coarse)
        self.assertLess(coarse.stdout.count(b"<path"), default.stdout.count(b"<path"), "fewer, larger circles")

    def items(self, entry):
        """The hidden list of the entry's menu items: 'SETNAME TYPE' for p0, p1, …"""
        path = entry if isinstance(entry, pathlib.Path) else self.folder / entry
        return next(p.text for p in ET.parse(path).iter(INX + "param") if p.get("name") == "items").split(",")

    def test_a_brush_draws_along_the_selected_path(self):
        document, group = self.generated(self.run_extension("opendeco-tools-flower-brush.inx", ["stroke"], name="brush"))
        stroke = document.getElementById("stroke").bounding_box(document.getElementById("layer1").composed_transform())
        box = group.bounding_box(group.getparent().composed_transform())
        self.assertLess(abs(box.center.x - stroke.center.x), 0.25 * stroke.width, "along the path")
        self.assertGreater(box.width, 0.8 * stroke.width)

    def test_a_bad_value_is_reported_and_changes_nothing(self):
        result = self.run_extension("opendeco-paper-wong.inx", extra=["--p0=-5"])
        self.assertNotEqual(result.returncode, 0)
        message = result.stderr.decode()
        self.assertIn("OpenDeco: deco run", message)
        self.assertIn("minRadius", message, "deco's message names the item")
        self.assertEqual(result.stdout, b"", "no document: Inkscape keeps its own")

if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
