// bench/shaded: a rippled surface of `triangles` triangles (two per grid cell), one module per
// grid row, for the shaded PNG benchmark (bench/shaded/run). A 3D scene: its heights are off z = 0.
var triangles = 1000000;

var side = Math.max(1, Math.round(Math.sqrt(triangles / 2)));

function height(x, y) { return 0.08 * Math.sin(9 * x) * Math.cos(7 * y); }

function Row(j) { this.j = j; }
Row.prototype.produce = function () { return kDontCallAgain; };
Row.prototype.render = function (api) {
  var y0 = this.j / side * 2 - 1, y1 = (this.j + 1) / side * 2 - 1;
  var below = new Vector3(-1, height(-1, y0), y0), above = new Vector3(-1, height(-1, y1), y1);
  for (var i = 1; i <= side; i++) {
    var x = i / side * 2 - 1;
    var b = new Vector3(x, height(x, y0), y0), a = new Vector3(x, height(x, y1), y1);
    api.Polygon([below, a, above]);
    api.Polygon([below, b, a]);
    below = b;
    above = a;
  }
};

function variableUpdated(name) {
  if (name != "triangles") return;
  side = Math.max(1, Math.round(Math.sqrt(triangles / 2)));
  Engine.clearModules();
  for (var j = 0; j < side; j++) Engine.addModule(new Row(j));
}

for (var j = 0; j < side; j++) Engine.addModule(new Row(j));
