// topology.js — the Topology system object (paper Section 5.1): labelled connections between
// modules. A connection goes one way, from m1 to m2, under a label that is an integer or a
// string (1 and "1" differ); the connections of a module under one label form a cyclic
// ordered array (the previous of the first is the last). Every picture below is drawn from
// Topology queries made in the render methods. Seven panels, left to right:
//
// Top row
//   1. Order: Topology.add, addFirst, addLast, addBefore, addAfter build a hub's array of six
//      beads; the hub draws a closed path through it with getFirst and getNext (so the order
//      shows as a star), a spoke to each bead from getAll, marks getFirst (filled) and getLast
//      (ringed), and an arrow from the first to getPrevious(first), the last.
//   2. Changing: setAll (with several arguments, or one array), remove(m1, label, m2),
//      replace (keeps the position), remove(m1, label) and remove(m1), and Engine.removeModule,
//      which takes a module's connections with it. A bead is filled when
//      Topology.isConnected(hub, "spoke", bead).
//   3. Topology.move(moduleTo, moduleFrom): in a chain a → b → c → d → e (labels "next" and
//      "prev"), a new bead n takes c's place; c is left without connections (grey).
//   4. kUpdateTopology: Engine.setParameter(kUpdateTopology, Topology, "garden", "plants")
//      makes every module added from a plant's produce join its parent's garden: each step
//      every plant sprouts one more, and the garden (the square) reaches all of them.
// Bottom row: pointer jumping on rings of 16 beads, two steps. Each bead starts with a "jump"
// to the next bead, and every step replaces it by its target's jump: the jumps double (1, 2,
// 4), and the rings show {16/4}: four squares — when the step reads the topology of its start.
//   5. …Old queries: Topology.getOld(Topology.getOld(this, "jump"), "jump").
//   6. Delayed updates, on a second topology: var web = new Topology;
//      web.setParameter(kDelayedUpdates, 1): the changes wait for the end of the produce pass,
//      so plain get reads the start of the step.
//   7. Neither: get on the live topology sees the beads before it already changed: not squares.
//
// Also good to know: Topology calls take modules that are in the engine (anything else is a
// TypeError naming the method and the argument); getPrevious / getNext / addBefore / addAfter /
// replace of a neighbour that is not there is an error; a module that removes itself in its
// produce (engine.removeModule(this)) stays in the engine, and in the topology, until the end
// of the produce pass, so that the modules after it can still ask about it (Listing 6 does).
//
// Run: deco run scriptals/api/topology.js --steps 3 -o topology.png

Engine.setSceneBBox(0, 40, 0, 20);
Engine.setParameter(kApplyFrame, 0);

function Bead(name, x, y) {
  this.name = name;
  this.pos = new Vector2(x, y);
}
// A module that only draws, with the given function.
function Panel(draw) { this.draw = draw; }
Panel.prototype.render = function (api) { this.draw(api); };

function bead(name, x, y) { return Engine.addModule(new Bead(name, x, y)); }
function names(list) { return list.map(function (m) { return m.name; }).join(" "); }
function ink(api, r, g, b, width) { api.Color(kStrokeColor, r, g, b); api.lineWidth(width || 1.5); }
function dot(api, m, filled) {
  api.Color(kFillColor, 0.2, 0.35, 0.7, filled ? 1 : 0);
  api.Circle(m.pos, 0.45);
  api.Color(kFillColor, 0, 0, 0, 0);
}
function line(api, m1, m2) { api.Line(m1.pos.x, m1.pos.y, m2.pos.x, m2.pos.y); }

// ---- 1. Order -----------------------------------------------------------------------------
var hub = bead("hub", 5, 15), around = [];
for (var i = 0; i < 6; i++)
  around.push(bead("b" + i, 5 + 3.5 * Math.cos(i * Math.PI / 3), 15 + 3.5 * Math.sin(i * Math.PI / 3)));
Topology.add(hub, "spoke", around[0]);                    // b0
Topology.add(hub, "spoke", around[1]);                    // b0 b1
Topology.addFirst(hub, "spoke", around[2]);               // b2 b0 b1
Topology.addLast(hub, "spoke", around[3]);                // b2 b0 b1 b3
Topology.addBefore(hub, "spoke", around[0], around[4]);   // b2 b4 b0 b1 b3
Topology.addAfter(hub, "spoke", around[3], around[5]);    // b2 b4 b0 b1 b3 b5
Engine.message("1. the hub's spokes: " + names(Topology.getAll(hub, "spoke")));

Engine.addModule(new Panel(function (api) {
  var first = Topology.getFirst(hub, "spoke"), last = Topology.getLast(hub, "spoke");
  ink(api, 0.75, 0.75, 0.75);
  Topology.getAll(hub, "spoke").forEach(function (m) { line(api, hub, m); });
  ink(api, 0.85, 0.45, 0.1, 2.5);
  var m = first;
  do {                                  // around the cyclic array, back to the first
    var next = Topology.getNext(hub, "spoke", m);
    line(api, m, next);
    m = next;
  } while (m !== first);
  ink(api, 0.2, 0.35, 0.7);
  Topology.getAll(hub, "spoke").forEach(function (m) { dot(api, m, m === first); });
  api.Circle(last.pos, 0.7);            // the last: ringed
  var previous = Topology.getPrevious(hub, "spoke", first);   // cyclic: the last
  ink(api, 0.1, 0.6, 0.3, 2);
  api.Line(first.pos.x, first.pos.y - 0.6, previous.pos.x, previous.pos.y - 0.6);
  ink(api, 0.2, 0.35, 0.7);
  dot(api, hub, false);
}));

// ---- 2. Changing ----------------------------------------------------------------------------
var hub2 = bead("hub2", 15, 15), ring2 = [];
for (var i = 0; i < 8; i++)
  ring2.push(bead("c" + i, 15 + 3.5 * Math.cos(i * Math.PI / 4), 15 + 3.5 * Math.sin(i * Math.PI / 4)));
Topology.setAll(hub2, "spoke", ring2[0], ring2[1], ring2[2], ring2[3]);   // several arguments
Topology.setAll(hub2, "extra", [ring2[6], ring2[7]]);                      // or one array
Topology.add(ring2[0], "spoke", hub2);
Topology.remove(hub2, "spoke", ring2[1]);              // one connection
Topology.replace(hub2, "spoke", ring2[3], ring2[5]);   // c3 → c5, in c3's place
Topology.add(hub2, "spoke", ring2[4]);
Engine.removeModule(ring2[4]);                         // its connections go with it
Topology.remove(hub2, "extra");                        // every connection under a label
Topology.remove(ring2[0]);                             // every connection of a module
Engine.message("2. hub2's spokes: " + names(Topology.getAll(hub2, "spoke")) +
               "; extra: " + Topology.getAll(hub2, "extra").length + "; c0 → hub2: " +
               Topology.isConnected(ring2[0], "spoke", hub2));

Engine.addModule(new Panel(function (api) {
  ink(api, 0.75, 0.75, 0.75);
  Topology.getAll(hub2, "spoke").forEach(function (m) { line(api, hub2, m); });
  ink(api, 0.2, 0.35, 0.7);
  ring2.forEach(function (m, i) {
    if (i !== 4) dot(api, m, Topology.isConnected(hub2, "spoke", m));   // c4 left the engine
  });
  dot(api, hub2, false);
}));

// ---- 3. move -----------------------------------------------------------------------------
var chain = [];
for (var i = 0; i < 5; i++) chain.push(bead("abcde"[i], 21 + 2 * i, 13));
for (var i = 0; i + 1 < chain.length; i++) {
  Topology.add(chain[i], "next", chain[i + 1]);
  Topology.add(chain[i + 1], "prev", chain[i]);
}
var n = bead("n", 25, 17);
Topology.move(n, chain[2]);   // n takes c's place: b → n → d, and n gets c's own arrays
Engine.message("3. after move: b → " + Topology.get(chain[1], "next").name + ", n → " +
               Topology.get(n, "next").name + ", n ← " + Topology.get(n, "prev").name +
               ", c has " + (Topology.getAll(chain[2], "next").length + Topology.getAll(chain[2], "prev").length) +
               " connections");

Engine.addModule(new Panel(function (api) {
  ink(api, 0.85, 0.45, 0.1, 2.5);
  [chain[0], chain[1], n, chain[3], chain[4]].forEach(function (m) {
    var next = Topology.get(m, "next");
    if (next !== undefined) line(api, m, next);
  });
  ink(api, 0.2, 0.35, 0.7);
  [chain[0], chain[1], n, chain[3], chain[4]].forEach(function (m) { dot(api, m, true); });
  ink(api, 0.7, 0.7, 0.7);
  dot(api, chain[2], false);
}));

// ---- 4. kUpdateTopology --------------------------------------------------------------------
var garden = bead("garden", 32, 15);
function Plant(x, y, spread) {
  Bead.call(this, "plant", x, y);
  this.spread = spread;
  this.sprouts = 0;
}
Plant.prototype.produce = function (engine) {
  var up = this.sprouts++ % 2 === 0 ? 1 : -1;
  // Added from this plant's produce: joins the plant's garden (kUpdateTopology).
  engine.addModule(new Plant(this.pos.x + 1.5 * this.sprouts, this.pos.y + up * this.spread, this.spread / 2));
};
var seedling = Engine.addModule(new Plant(33.5, 15, 2.4));
Topology.add(seedling, "garden", garden);
Topology.add(garden, "plants", seedling);
Engine.setParameter(kUpdateTopology, Topology, "garden", "plants");

Engine.addModule(new Panel(function (api) {
  ink(api, 0.1, 0.6, 0.3);
  Topology.getAll(garden, "plants").forEach(function (m) {
    line(api, garden, m);
    dot(api, m, Topology.get(m, "garden") === garden);
  });
  ink(api, 0.2, 0.35, 0.7);
  api.Polygon([new Vector2(31.4, 14.4), new Vector2(32.6, 14.4), new Vector2(32.6, 15.6), new Vector2(31.4, 15.6)]);
}));

// ---- 5, 6, 7. Pointer jumping --------------------------------------------------------------
var web = new Topology;              // a second topology of its own

// A ring bead: `jumps` steps of pointer jumping, reading the topology as `read` says.
function Jumper(name, x, y, topology, label, read) {
  Bead.call(this, name, x, y);
  this.topology = topology;
  this.label = label;
  this.read = read;
  this.jumps = 2;
}
Jumper.prototype.produce = function () {
  var t = this.topology, label = this.label;
  var target = this.read === "old" ? t.getOld(t.getOld(this, label), label) : t.get(t.get(this, label), label);
  t.setAll(this, label, target);
  return --this.jumps > 0 ? kCallAgain : kDontCallAgain;
};

function jumpRing(cx, topology, label, read) {
  var beads = [];
  for (var i = 0; i < 16; i++) {
    var a = Math.PI / 2 - i * Math.PI / 8;
    beads.push(Engine.addModule(new Jumper("j" + i, cx + 4 * Math.cos(a), 5 + 4 * Math.sin(a), topology, label, read)));
  }
  for (var i = 0; i < 16; i++) topology.add(beads[i], label, beads[(i + 1) % 16]);
  Engine.addModule(new Panel(function (api) {
    ink(api, 0.85, 0.45, 0.1, 2);
    beads.forEach(function (m) { line(api, m, topology.get(m, label)); });
    ink(api, 0.2, 0.35, 0.7);
    beads.forEach(function (m) { dot(api, m, true); });
  }));
}
jumpRing(5, Topology, "jump", "old");       // 5. …Old queries
jumpRing(15, web, "jump", "current");       // 6. delayed updates
jumpRing(25, Topology, "naive", "current"); // 7. neither
web.setParameter(kDelayedUpdates, 1);       // from now on web's changes wait for the pass end
Engine.message("6. web's kDelayedUpdates: " + web.getParameter(kDelayedUpdates) +
               ", the global Topology's: " + Topology.getParameter(kDelayedUpdates));
