// Tests of the JS prelude's value types (src/script/js/vector.js, frame.js, random.js), loaded as
// plain scripts into one node:vm context the way JavaScriptCore evaluates them. Frames and the
// PRNG run the shared table tests/fixtures/frame_cases.json that the C++ twins also run.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import vm from "node:vm";

const root = new URL("../../", import.meta.url);
const context = vm.createContext({});
for (const name of ["vector.js", "frame.js", "random.js"]) {
  const file = new URL(`src/script/js/${name}`, root);
  vm.runInContext(readFileSync(file, "utf8"), context, { filename: file.pathname });
}
const { Vector2, Vector3, Vector4, Frame2, Frame2d, Frame3 } = context;
const fixture = JSON.parse(readFileSync(new URL("tests/fixtures/frame_cases.json", root), "utf8"));
const run = (code) => vm.runInContext(code, context);
const ContextTypeError = run("TypeError");

// Components as a plain array, so values from the other realm compare with deepEqual.
const parts = (v) => Object.keys(v).map((k) => v[k]);

function near(actual, expected, tolerance, what) {
  assert.equal(actual.length, expected.length, `${what}: dimension`);
  actual.forEach((a, i) => {
    assert.ok(Math.abs(a - expected[i]) <= tolerance, `${what}[${i}]: ${a} is not ${expected[i]}`);
  });
}

// ---- Vectors --------------------------------------------------------------------------------

test("vector constructors: no parentheses, components, copies", () => {
  assert.deepEqual(parts(run("new Vector3")), [0, 0, 0]);
  assert.deepEqual(parts(run("new Vector2")), [0, 0]);
  assert.deepEqual(parts(run("new Vector4")), [0, 0, 0, 0]);
  assert.deepEqual(parts(new Vector3(1, 2)), [1, 2, 0]);
  assert.deepEqual(parts(new Vector4(1, 2, 3, 4)), [1, 2, 3, 4]);
  assert.deepEqual(Object.keys(new Vector4(1, 2, 3, 4)), ["x", "y", "z", "w"]);
  const a = new Vector3(1, 2, 3);
  const b = new Vector3(a);
  assert.notEqual(a, b);
  assert.deepEqual(parts(b), [1, 2, 3]);
  assert.deepEqual(parts(new Vector3(new Vector2(5, 6))), [5, 6, 0]);
  assert.deepEqual(parts(new Vector2(new Vector4(1, 2, 3, 4))), [1, 2]);
  assert.deepEqual(parts(new Vector3({ x: 7, y: 8 })), [7, 8, 0]);
  assert.ok(a instanceof Vector3 && !(a instanceof Vector2));
  assert.equal(a.constructor, Vector3);
});

test("vector fields are the only enumerable properties", () => {
  const keys = [];
  for (const k in new Vector2(1, 2)) keys.push(k);
  assert.deepEqual(keys, ["x", "y"]);
});

test("length, lengthSquared, dot", () => {
  assert.equal(new Vector2(3, 4).length(), 5);
  assert.equal(new Vector3(2, 3, 6).length(), 7);
  assert.equal(new Vector3(2, 3, 6).lengthSquared(), 49);
  assert.equal(new Vector4(1, 1, 1, 1).length(), 2);
  assert.equal(new Vector3(1, 2, 3).dot(new Vector3(4, -5, 6)), 12);
  assert.equal(new Vector2(3, 4).dot(new Vector2(-4, 3)), 0);
});

test("normalize works in place and keeps the zero vector", () => {
  const v = new Vector3(0, 3, 4);
  assert.equal(v.normalize(), v);
  assert.deepEqual(parts(v), [0, 0.6, 0.8]);
  assert.deepEqual(parts(new Vector2(-2, 0).normalize()), [-1, 0]);
  assert.deepEqual(parts(new Vector4(0, 0, 0, 5).normalize()), [0, 0, 0, 1]);
  assert.deepEqual(parts(new Vector3().normalize()), [0, 0, 0]);
  assert.deepEqual(Object.keys(new Vector2(1, 1).normalize()), ["x", "y"]);
});

test("cross: Vector3 gives a Vector3, Vector2 the z of the 3D product", () => {
  const c = new Vector3(1, 0, 0).cross(new Vector3(0, 1, 0));
  assert.ok(c instanceof Vector3);
  assert.deepEqual(parts(c), [0, 0, 1]);
  assert.deepEqual(parts(new Vector3(1, 2, 3).cross(new Vector3(4, 5, 6))), [-3, 6, -3]);
  assert.equal(new Vector2(1, 0).cross(new Vector2(0, 1)), 1);
  assert.equal(new Vector2(2, 3).cross(new Vector2(4, 5)), -2);
  const d = new Vector4(1, 2, 3, 9).cross(new Vector4(4, 5, 6, 9));
  assert.ok(d instanceof Vector4);
  assert.deepEqual(parts(d), [-3, 6, -3, 0]);  // of the xyz parts, w = 0
});

test("toString", () => {
  assert.equal(String(new Vector3(1, 2, 3)), "(1, 2, 3)");
  assert.equal(String(new Vector2(0.5, -1)), "(0.5, -1)");
  assert.equal(new Vector4(1, 2, 3, 4).toString(), "(1, 2, 3, 4)");
});

test("operator protocol: + - * / neg return new vectors", () => {
  const a = new Vector3(1, 2, 3);
  const b = new Vector3(4, -5, 6);
  const sum = a.__add(b);
  assert.ok(sum instanceof Vector3);
  assert.deepEqual(parts(sum), [5, -3, 9]);
  assert.deepEqual(parts(a.__sub(b)), [-3, 7, -3]);
  assert.deepEqual(parts(a.__mul(2)), [2, 4, 6]);
  assert.deepEqual(parts(a.__rmul(2)), [2, 4, 6]);
  assert.deepEqual(parts(a.__mul(b)), [4, -10, 18]);
  assert.deepEqual(parts(a.__div(2)), [0.5, 1, 1.5]);
  assert.deepEqual(parts(b.__div(new Vector3(2, 5, 3))), [2, -1, 2]);
  assert.deepEqual(parts(a.__neg()), [-1, -2, -3]);
  assert.deepEqual(parts(new Vector2(1, 2).__mul(3)), [3, 6]);
  assert.ok(new Vector2(1, 2).__mul(3) instanceof Vector2);
  assert.deepEqual(parts(new Vector4(1, 2, 3, 4).__sub(new Vector4(1, 1, 1, 1))), [0, 1, 2, 3]);
  assert.deepEqual(parts(a), [1, 2, 3], "operands are not mutated");
  assert.deepEqual(parts(b), [4, -5, 6], "operands are not mutated");
});

test("operator protocol: mixing dimensions gives the larger one", () => {
  const v2 = new Vector2(1, 2);
  const v3 = new Vector3(10, 20, 30);
  const v4 = new Vector4(1, 1, 1, 1);
  assert.ok(v2.__add(v3) instanceof Vector3);
  assert.deepEqual(parts(v2.__add(v3)), [11, 22, 30]);
  assert.deepEqual(parts(v3.__sub(v2)), [9, 18, 30]);
  assert.deepEqual(parts(v2.__sub(v3)), [-9, -18, -30]);
  assert.deepEqual(parts(v3.__add(v4)), [11, 21, 31, 1]);
  assert.deepEqual(parts(v2.__mul(v3)), [10, 40, 0]);
  assert.ok(v4.__add(v2) instanceof Vector4);
});

test("operator protocol: ==", () => {
  assert.equal(new Vector3(1, 2, 3).__eq(new Vector3(1, 2, 3)), true);
  assert.equal(new Vector3(1, 2, 3).__eq(new Vector3(1, 2, 4)), false);
  assert.equal(new Vector2(1, 2).__eq(new Vector3(1, 2, 0)), false, "different dimensions");
  assert.equal(new Vector2(0, 1).__eq(new Vector2(-0, 1)), true);
  assert.equal(new Vector2(NaN, 1).__eq(new Vector2(NaN, 1)), false);
  assert.equal(new Vector2(1, 2).__eq({ x: 1, y: 2 }), false, "not a vector");
  assert.equal(new Vector2(1, 2).__eq(3), false);
  assert.equal(new Vector2(1, 2).__eq(null), false);
});

test("operator protocol: vector + string concatenates", () => {
  assert.equal(new Vector3(1, 2, 3).__add(" m"), "(1, 2, 3) m");
});

test("operator protocol: undefined combinations throw a TypeError", () => {
  assert.throws(() => new Vector3(1, 2, 3).__add(1), /Vector3 \+ number/);
  assert.throws(() => new Vector3(1, 2, 3).__sub(undefined), ContextTypeError);
  assert.throws(() => new Vector2(1, 2).__mul(new Frame2()), /Vector2 \* Frame2/);
});

// ---- Frames ---------------------------------------------------------------------------------

const frameTypes = [
  ["Frame2", Frame2, Vector2, 2],
  ["Frame3", Frame3, Vector3, 3],
];
const matrixFields = ["rx", "ry", "rz", "hx", "hy", "hz", "ux", "uy", "uz", "px", "py", "pz"];
// Methods whose only argument may be a vector or its numbers spread out.
const spreadable = new Set(["translate", "setPosition", "setHeading", "setUp", "setRight", "setSize", "addToHeading"]);

// A fixture vector [x, y, z] as the given argument form.
function asVector(a, form) {
  if (form === "object") return a.length > 2 ? { x: a[0], y: a[1], z: a[2] } : { x: a[0], y: a[1] };
  return a.length > 2 ? new Vector3(...a) : new Vector2(...a);
}

function build(ops, Frame, form) {
  let f = new Frame();
  for (const [name, ...args] of ops) {
    if (name === "multiply") {
      const product = f.multiply(build(args[0], Frame, form));
      assert.ok(product instanceof Frame && product !== f);
      f = product;
    } else if (name === "inverse") {
      const inverse = f.inverse();
      assert.ok(inverse instanceof Frame && inverse !== f);
      f = inverse;
    } else {
      const spread = form === "numbers" && spreadable.has(name) && Array.isArray(args[0]);
      const values = spread ? args[0] : args.map((a) => (Array.isArray(a) ? asVector(a, form) : a));
      assert.equal(f[name](...values), f, `${name} returns this`);
    }
  }
  return f;
}

for (const [typeName, Frame, Vector, dim] of frameTypes) {
  for (const form of ["vector", "object", "numbers"]) {
    test(`${typeName} runs the shared frame cases (arguments as ${form})`, () => {
      const tolerance = fixture.tolerance;
      for (const c of fixture.frames) {
        const f = build(c.ops, Frame, form);
        const expect = c.expect ?? {};
        const what = (key) => `${c.name}: ${key}`;
        for (const key of ["position", "heading", "up", "right", "size"]) {
          if (!(key in expect)) continue;
          const v = f[key]();
          assert.ok(v instanceof Vector, what(`${key}() is a Vector${dim}`));
          near(parts(v), expect[key].slice(0, dim), tolerance, what(key));
        }
        if (expect.matrix) near(matrixFields.map((k) => f[k]), expect.matrix, tolerance, what("matrix"));
        for (const [method, point, result] of c.calls ?? []) {
          const v = f[method](asVector(point, form));
          assert.ok(v instanceof Vector, what(`${method} gives a Vector${dim}`));
          near(parts(v), result.slice(0, dim), tolerance, what(method));
        }
      }
    });
  }
}

test("Frame2 and Frame3 compute the same 12 numbers", () => {
  for (const c of fixture.frames) {
    const a = build(c.ops, Frame2, "vector");
    const b = build(c.ops, Frame3, "vector");
    assert.ok(a.__eq(b), c.name);
  }
});

test("Frame2d is Frame2; constructors without parentheses give the identity", () => {
  assert.equal(Frame2d, Frame2);
  assert.equal(context.Frame2d, context.Frame2);
  for (const expr of ["new Frame2", "new Frame2d", "new Frame3"]) {
    const f = run(expr);
    assert.deepEqual(Object.keys(f), matrixFields);
    assert.deepEqual(parts(f), [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0]);
  }
  const keys = [];
  for (const k in new Frame3()) keys.push(k);
  assert.deepEqual(keys, matrixFields, "only the 12 numbers are enumerable");
});

test("copying frames: constructors and copy()", () => {
  const f = new Frame3().translate(1, 2, 3).rotateDeg(30).setSize(2);
  const g = new Frame2(f);
  assert.ok(g instanceof Frame2);
  assert.deepEqual(parts(g), parts(f));
  const h = new Frame3(g);
  assert.ok(h.__eq(f));
  const k = f.copy();
  assert.ok(k instanceof Frame3 && k !== f && k.__eq(f));
  k.advance(1);
  assert.equal(k.__eq(f), false, "the copy is independent");
  assert.ok(new Frame2(null).__eq(new Frame2()));
  assert.throws(() => new Frame2(new Vector2(1, 2)), ContextTypeError);
});

test("Frame2 returns Vector2 and Frame3 Vector3", () => {
  const p = new Vector3(1, 2, 3);
  for (const [, Frame, Vector] of frameTypes) {
    const f = new Frame().rotatePitch(10);
    for (const v of [f.position(), f.heading(), f.up(), f.right(), f.size(), f.applyToPoint(p), f.applyToVector(p), f.toLocalCoords(p), f.__mul(p)]) {
      assert.ok(v instanceof Vector);
    }
  }
  assert.deepEqual(Object.keys(new Frame2().position()), ["x", "y"]);
});

test("heading() of a Frame2 is normalized in 3D before dropping z", () => {
  const f = new Frame2().rotatePitch(60);
  near(parts(f.heading()), [0, 0.5], 1e-15, "heading");
});

test("setSize: one number sets all three; a missing z keeps the z size", () => {
  const f = new Frame3().setSize(2);
  near(parts(f.size()), [2, 2, 2], 0, "setSize(2)");
  f.setSize(3, 4);
  near(parts(f.size()), [3, 4, 2], 0, "setSize(3, 4)");
  f.setSize(new Vector2(5, 6));
  near(parts(f.size()), [5, 6, 2], 0, "setSize(Vector2)");
  f.setSize(1, 2, 3);
  near(parts(f.size()), [1, 2, 3], 0, "setSize(1, 2, 3)");
});

test("vector-like arguments may be any dimension", () => {
  const f = new Frame3().setPosition(new Vector2(1, 2));
  near(parts(f.position()), [1, 2, 0], 0, "setPosition(Vector2)");
  f.setPosition(new Vector4(4, 5, 6, 7));
  near(parts(f.position()), [4, 5, 6], 0, "setPosition(Vector4)");
  f.setPosition(7, 8);
  near(parts(f.position()), [7, 8, 0], 0, "setPosition(x, y)");
  near(parts(new Frame3().applyToPoint(1, 2, 3)), [1, 2, 3], 0, "applyToPoint(x, y, z)");
  const g = new Frame3().rotateDeg(90, new Vector2(1, 0));
  near(parts(g.position()), [1, 1, 0], 1e-15, "rotateDeg(angle, Vector2)");
});

test("frame operators: frame * frame, frame * vector, ==", () => {
  const a = new Frame2().translate(1, 0);
  const b = new Frame2().rotateDeg(90);
  const ab = a.__mul(b);
  assert.ok(ab instanceof Frame2 && ab !== a && ab !== b);
  assert.ok(ab.__eq(a.multiply(b)));
  near(parts(ab.position()), [1, 0], 1e-15, "a * b");
  near(parts(b.__mul(a).position()), [0, -1], 1e-15, "b * a");
  near(parts(ab.__mul(new Vector2(1, 0))), [1, -1], 1e-15, "(a * b) * point");
  assert.deepEqual(parts(a.position()), [1, 0], "operands are not mutated");
  assert.equal(a.__eq(new Frame3().translate(1, 0, 0)), true, "Frame2 and Frame3 compare by value");
  assert.equal(a.__eq(b), false);
  assert.equal(a.__eq(new Vector2(1, 0)), false);
  assert.throws(() => a.__mul(2), ContextTypeError);
  assert.throws(() => a.multiply(new Vector2(1, 0)), ContextTypeError);
});

test("frame toString", () => {
  assert.equal(
    String(new Frame2().translate(1, 2)),
    "Frame2(right (1, 0, 0), heading (0, 1, 0), up (0, 0, 1), position (1, 2, 0))",
  );
});

test("the inverse and the local rotations do not leak into each other", () => {
  // rotateDeg(angle, point) and toLocalCoords use internal scratch frames; interleaving them
  // with other frames must not change those frames.
  const f = new Frame3().translate(1, 2, 3).rotateDeg(30);
  const before = f.copy();
  const g = new Frame3().rotateDeg(45, new Vector3(1, 1, 0));
  g.toLocalCoords(new Vector3(1, 2, 3));
  assert.ok(f.__eq(before));
  near(parts(f.toLocalCoords(f.applyToPoint(new Vector3(4, 5, 6)))), [4, 5, 6], 1e-12, "round trip");
});

// ---- Random ---------------------------------------------------------------------------------

test("the random twin reproduces the pinned C++ outputs bit for bit", () => {
  for (const c of fixture.prng) {
    const state = new Uint32Array(4);
    context.__decoRandomReseed(state, c.seed);
    assert.deepEqual([...state], c.state, `state after reseed(${c.seed})`);
    for (const expected of c.nextDouble) assert.ok(Object.is(context.__decoRandomNext(state), expected));
  }
});

test("random: reseeding reproduces the stream, values lie in [0, 1) with mean 1/2", () => {
  const state = new Uint32Array(4);
  context.__decoRandomReseed(state, 7);
  const first = Array.from({ length: 50 }, () => context.__decoRandomNext(state));
  context.__decoRandomReseed(state, 7);
  for (const v of first) assert.equal(context.__decoRandomNext(state), v);
  let sum = 0;
  const n = 100000;
  for (let i = 0; i < n; i++) {
    const v = context.__decoRandomNext(state);
    assert.ok(v >= 0 && v < 1);
    sum += v;
  }
  assert.ok(Math.abs(sum / n - 0.5) < 0.005);
  context.__decoRandomReseed(state, -1);
  const wrapped = [...state];
  context.__decoRandomReseed(state, 0xffffffff);
  assert.deepEqual([...state], wrapped, "seeds are taken modulo 2^32");
});

test("the prelude defines only its globals", () => {
  const names = Object.getOwnPropertyNames(context).sort();
  assert.deepEqual(names, ["Frame2", "Frame2d", "Frame3", "Vector2", "Vector3", "Vector4", "__decoRandomNext", "__decoRandomReseed"]);
});
