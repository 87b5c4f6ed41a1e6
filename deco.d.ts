// deco.d.ts — TypeScript declarations of the scriptal API as OpenDeco implements it (paper
// Appendices A–D, docs/scriptal-api.md), for editors: completion and hover documentation in
// scriptals. scriptals/jsconfig.json includes this file. It describes src/script/js/*.js and
// src/core/constants.h; keep it in step with them.
//
// Not declared because not implemented yet: the user object RenderToImage.
//
// Scriptal code is rewritten before it runs so that + - * / unary - == != work on vectors and
// frames (vector ± vector, vector * scalar, scalar * vector, vector / scalar, -vector,
// vector == vector, frame * frame, frame * point). TypeScript cannot express that, which is why
// jsconfig.json leaves type checking (checkJs) off.

// ---------------------------------------------------------------------------------------------
// Constants (src/core/constants.h). Wherever a constant is expected, its name as a string is
// accepted too: "kApplyFrame", "ApplyFrame", "apply frame"; case and spaces do not matter, and
// the prefixes "k" and "kModule" may be left out ("save render calls" = kModuleSaveRenderCalls).

/** Return code of produce/render: do not call this method again (0). */
declare const kDontCallAgain: number;
/** Return code of produce/render: call this method again next time (1); returning nothing means the same. */
declare const kCallAgain: number;

/** RenderAPI.Color kind: the stroke (outline) colour (0). */
declare const kStrokeColor: number;
/** RenderAPI.Color kind: the fill colour (1); fills start transparent. */
declare const kFillColor: number;

/** RenderAPI.setMaterial face: the front, the side the normals point to (951). */
declare const kFront: number;
/** RenderAPI.setMaterial face: the back (952). */
declare const kBack: number;
/** RenderAPI.setMaterial face: both (953). */
declare const kFrontAndBack: number;

/** Engine parameter (101): 1 (default) applies each module's `frame` before its render; 0 leaves it to the render. */
declare const kApplyFrame: number;
/** Engine parameter (102): where modules added during produce go: kInsertAtEnd (default) or kKeepInPlace. */
declare const kInsertModule: number;
/** Engine parameter (103): 1 calls the modules' environment methods in an order drawn from the engine's generator. */
declare const kRandomEnvironment: number;
/** Engine parameter (104): 1 calls a module's render once, and again only after setModuleParameter(m, kCall, kRender, 1). */
declare const kIncrementalRender: number;
/** Engine parameter (105): 1 asks the host to start the simulation by itself. */
declare const kRunSimulation: number;
/** Engine parameter (106): the number of steps a non-interactive run performs (`deco run` without --steps). */
declare const kNumSimulationSteps: number;
/** Engine parameter (107): set when the user cancelled the run. */
declare const kCancelled: number;
/** Engine parameter (108): `Engine.setParameter(kUpdateTopology, topology, parentLabel, childLabel)`: a module N added from the produce of M, where M is connected to P under parentLabel, gets N → P under parentLabel and P → N under childLabel. */
declare const kUpdateTopology: number;
/** Engine parameter (109): the scene's y direction, `Engine.setParameter(kSceneYDown, 1)` for y down (a document: the Flash stage, a Photoshop fill), 0 for y up (the paper's figures). Hosts draw the scene that way unless told otherwise (`deco run --y-down` / `--y-up`); undeclared, `deco run` and the studio draw y up. */
declare const kSceneYDown: number;
/** Value of kInsertModule (120): new modules go to the end of the module list. */
declare const kInsertAtEnd: number;
/** Value of kInsertModule (121): new modules go right after the module that created them, in order. */
declare const kKeepInPlace: number;

/** Module parameter (201): followed by kProduce or kRender and 1 or 0, switches that method on or off. */
declare const kCall: number;
/** Module parameter (202): 1 marks the module as processed in this step (its produce is not called). */
declare const kModuleProcessed: number;
/** Module parameter (203): 1 or 0, overrides kApplyFrame for this module. */
declare const kModuleApplyFrame: number;
/** Module parameter (204): 1 (default) saves the module's render calls, to replay them when its render is not called. */
declare const kModuleSaveRenderCalls: number;
/** Module parameter (205): 1 keeps the module out of the host's undo steps. */
declare const kModuleDontUndo: number;
/** With kCall (210): the module's produce method. */
declare const kProduce: number;
/** With kCall (211): the module's render method. */
declare const kRender: number;

/** RenderAPI parameter (301): the module being rendered (set by the engine). */
declare const kModuleID: number;
/** RenderAPI parameter (302): an id for the geometry that follows, within the module. */
declare const kGeometryID: number;
/** RenderAPI parameter (303): the group (layer) id of the geometry that follows. */
declare const kRenderID: number;
/** RenderAPI parameter (304): the drawing order of groups: kRenderOnTop, kRenderOnBottom, kRenderBelow or kRenderAbove. */
declare const kRenderOrder: number;
/** Value of kRenderOrder (305): on top of everything. */
declare const kRenderOnTop: number;
/** Value of kRenderOrder (306): below everything. */
declare const kRenderOnBottom: number;
/** Value of kRenderOrder (307): below a given group. */
declare const kRenderBelow: number;
/** Value of kRenderOrder (308): above a given group. */
declare const kRenderAbove: number;
/** RenderAPI parameter (309): merge the module's geometry into a single shape. */
declare const kUseSingleShape: number;
/** RenderAPI parameter (310): merge overlapping polygons. */
declare const kMergePolygons: number;
/** RenderAPI parameter (311): pick all geometry, not only the top shape. */
declare const kPickAllGeometry: number;
/** RenderAPI parameter (312): marks the geometry that follows as an interactive handle. */
declare const kDecoHandleFlag: number;
/** RenderAPI parameter (313): marks the geometry that follows as an inactive handle. */
declare const kDecoInactiveHandle: number;
/** RenderAPI getParameter (314): the renderer's name ("Flash": the hosts keep timeline frames; "OpenDeco" in a pattern fill). */
declare const kRenderAPIname: number;
/** RenderAPI getParameter (315): [min, max] (Vector3s), the scene window stretched to the stage's aspect ratio (docs/scriptal-api.md "Stage measures"); in a pattern fill the fill area. Needs Engine.setSceneBBox. */
declare const kUpdatedBoundingBox: number;
/** RenderAPI parameter (316): "DeleteGroupShape". */
declare const kDeleteGroupShape: number;
/** RenderAPI getParameter (317), also "BBoxScale": a Vector3 of scene units per stage pixel, per axis (deco run: its output image). Needs Engine.setSceneBBox. */
declare const kBBoxScale: number;

/** RenderAPI.command (401): start a new group and undo step. */
declare const kCommandNewGroup: number;
/** RenderAPI.command (402): move to the next animation frame. */
declare const kCommandNextFrame: number;
/** With kCommandNextFrame (403): the next frame starts empty. */
declare const kEmptyFrame: number;
/** RenderAPI.command (404): start a progress task (Photoshop), with a fraction. */
declare const kpsStartTask: number;
/** RenderAPI.command (405): finish the progress task. */
declare const kpsFinishTask: number;

/** Pattern fill, RenderAPI.getParameter (1001): the fill area's size in pixels (a Vector). */
declare const kpsSize: number;
/** Pattern fill, RenderAPI.getParameter (1002): the fill area's top-left corner in the document (a Vector). */
declare const kpsOrigin: number;
/** Pattern fill, RenderAPI.getParameter (1003): the pattern, an Image. */
declare const kpsPattern: number;
/** Pattern fill, RenderAPI.getParameter (1004): the selected paths, an array of Geometry. */
declare const kpsSelectedPaths: number;
/** Pattern fill, RenderAPI.getParameter (1005): the size of the visible part of the document (a Vector). */
declare const kpsVisibleSize: number;
/** Pattern fill, RenderAPI.getParameter (1006): the top-left corner of the visible part of the document (a Vector). */
declare const kpsVisibleOrigin: number;
/** Pattern fill, RenderAPI.getParameter (1007): the foreground colour (.r .g .b). */
declare const kpsForegroundColor: number;
/** Pattern fill, RenderAPI.setParameter (1008): the script's estimate of the pixel coverage. */
declare const kpsPixelCoverage: number;
/** Pattern fill, RenderAPI.getParameter (1009): whether the host renders with OpenGL. */
declare const kpsUseOpenGL: number;
/** Image / RenderAPI parameter (1010): how the fill colour tints the image's pixels, a kpsBlend constant (default kpsBlendMultiply: a white fill colour leaves the image unchanged; the fill colour's alpha is the tint's strength). */
declare const kpsColorBlendMode: number;
/** Image / RenderAPI parameter (1011): how the placed image composites onto what is below, a kpsBlend constant (default kpsBlendNormal). */
declare const kpsPatternBlendMode: number;
/** Blend mode (1050) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendNormal: number;
/** Blend mode (1051) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendDarken: number;
/** Blend mode (1052) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLighten: number;
/** Blend mode (1053) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendHue: number;
/** Blend mode (1054) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendSaturation: number;
/** Blend mode (1055) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendColor: number;
/** Blend mode (1056) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLuminosity: number;
/** Blend mode (1057) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendMultiply: number;
/** Blend mode (1058) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendScreen: number;
/** Blend mode (1059) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendDissolve: number;
/** Blend mode (1060) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendOverlay: number;
/** Blend mode (1061) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendHardLight: number;
/** Blend mode (1062) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendSoftLight: number;
/** Blend mode (1063) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendDifference: number;
/** Blend mode (1064) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendExclusion: number;
/** Blend mode (1065) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendColorDodge: number;
/** Blend mode (1066) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendColorBurn: number;
/** Blend mode (1067) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLinearDodge: number;
/** Blend mode (1068) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLinearBurn: number;
/** Blend mode (1069) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLinearLight: number;
/** Blend mode (1070) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendVividLight: number;
/** Blend mode (1071) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendPinLight: number;
/** Blend mode (1072) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendHardMix: number;
/** Blend mode (1073) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendLighterColor: number;
/** Blend mode (1074) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendDarkerColor: number;
/** Blend mode (1075) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendSubtraction: number;
/** Blend mode (1076) for kpsColorBlendMode / kpsPatternBlendMode. */
declare const kpsBlendDivide: number;
/** Engine.addEnvironment's flag (800): the environment receives no input events. */
declare const kEnvDontProcessEvents: number;

/** Topology parameter (501): 1 records connection changes and applies them, in order, at the end of the produce pass; Engine.removeModule calls made in the pass then wait for its end too. */
declare const kDelayedUpdates: number;
/** The label (502) of SymmetryTopology's connections, both ways between a Symmetry and the modules it affects. */
declare const kSymmetryLabel: number;
/** Geometry.render flag (1): render only the bounding box, as one polygon (also what a module's render receives from an environment). */
declare const kRenderGeometryBBox: number;
/** Geometry.getValue (901): the bounding box, [min, max] as Vector2s; null when empty. */
declare const kGetBoundingBox: number;
/** Geometry.getValue (902): the length of the flattened outline, pieces in the order added (rings include their closing edge). */
declare const kGetGeometryLength: number;
/** Geometry.getValue (903), distance: the point at that distance along the geometry (clamped to [0, length]). */
declare const kGetPointAlongGeometry: number;
/** Geometry.getValue (904), distance: the unit normal there — the tangent turned 90° counter-clockwise. */
declare const kGetNormalAlongGeometry: number;

/** EnvironmentCollision.collides (701): test without storing what was drawn. */
declare const kDontAddGeometry: number;
/** EnvironmentCollision.addObstacle (702): the obstacle is not drawn into the scene. */
declare const kDontRenderGeometry: number;
/** EnvironmentCollision.setParameter (703): 1 lets geometry grow beyond the scene box; 0 (default) makes the box a wall. */
declare const kGrowGrid: number;
/** EnvironmentCollision.setBoundary (704): the boundary's inside is forbidden instead of required. */
declare const kBoundaryOutside: number;

/** Brush (850): `EnvironmentBrush.query(kBrushGetMouseInfo)` returns a DecoBrushMouseInfo. */
declare const kBrushGetMouseInfo: number;

/** PointGrid (860): `collides(point, kPointGridAddWhenNoCollision)` stores the point when its cell is free. */
declare const kPointGridAddWhenNoCollision: number;

/** The PointGrid environment (src/env/point_grid_environment.h), `Engine.addEnvironment("PointGrid")`: a density grid over the scene window. */
interface DecoPointGrid extends DecoEnvironment {
  /** Lays width × height cells over the scene window; flag 0 empties the grid, any other keeps the stored points. */
  initialize(flag: number, width: number, height: number): void;
  /** True when a stored point lies in the cell of `point` (scene units); else false, and with kPointGridAddWhenNoCollision the point is stored. */
  collides(point: DecoPoint, flag?: DecoConstant): boolean;
  /** The stored points and the grid's size (0 × 0 before initialize). */
  query(): { points: number; width: number; height: number };
}

/** What the Brush environment reports (src/env/brush_environment.h): the pointer in scene units. */
interface DecoBrushMouseInfo {
  /** The last pointer position, in scene units ((0, 0, 0) before any event). */
  mousepos: Vector3;
  /** 1 from a pointer down to its pointer up, else 0. */
  buttondown: number;
  /** The unit direction of the stroke's last move; null before the stroke has moved. */
  mousedir: Vector3 | null;
  /** The shipped tools' scale 0…100: a pen's pressure × 100; 0 for a mouse (test it: `if (info.pressure)`). */
  pressure: number;
  /** Pen bearing in degrees counter-clockwise from +x (0 for an upright pen or a mouse). */
  bearing: number;
  /** The handle being dragged (kDecoHandleFlag geometry picked at pointer down): its kGeometryID, else its module's id; null for none. */
  handle: number | null;
}

/** BiggestCircle (751): `delayedQuery(kBigCircleSetCreateMethod, object, "create")` registers the
 * method the environment calls as `create(module, goalC, goalRadius)` (module: one touching the
 * circle, or null); a non-null return means the circle was filled (paper Listing 3). */
declare const kBigCircleSetCreateMethod: number;
/** BiggestCircle (752): `send(kBigCircleFindCircle)`: at the end of this environment pass, find the
 * largest empty circle and call the create method for it. */
declare const kBigCircleFindCircle: number;
/** BiggestCircle (753): `query(kBigCircleGetCircle)` returns a DecoBigCircleAnswer. */
declare const kBigCircleGetCircle: number;
/** BiggestCircle (754): `query(kBigCircleSetMinRadius, r)`: stop (done) once the circle is smaller. */
declare const kBigCircleSetMinRadius: number;
/** BiggestCircle (755): `query(kBigCircleSetBoundary, min, max)`: the boundary rectangle (default:
 * the scene window of Engine.setSceneBBox). */
declare const kBigCircleSetBoundary: number;

/** What EnvironmentBiggestCircle.query(kBigCircleGetCircle) returns: the last circle found (found is
 * false before the first search), whether the search has stopped, and how many circles were filled. */
interface DecoBigCircleAnswer {
  center: Vector3;
  radius: number;
  found: boolean;
  done: boolean;
  count: number;
}

/** A constant (one of the k* numbers) or its name as a string, e.g. "apply frame". */
type DecoConstant = number | string | boolean;

/** What produce and render return: kCallAgain (or nothing, or true) or kDontCallAgain (or false). */
type DecoCallResult = number | boolean | void;

// ---------------------------------------------------------------------------------------------
// Vectors (paper Appendix C). Fields are plain numbers; operators work after the rewrite (see the
// top of this file). Mixing dimensions gives the larger one, a missing component counting as 0.

/** Anything with x and y (and maybe z): a vector, or the numbers of one. */
interface DecoPoint {
  x: number;
  y: number;
  z?: number;
}

/** A 2D vector. `new Vector2(x, y)`, or `new Vector2(v)` to copy; missing components are 0. */
declare class Vector2 {
  /** A vector from components, 0 where missing. */
  constructor(x?: number, y?: number);
  /** A copy of another vector (its x and y). */
  constructor(v: DecoPoint);
  /** The x component. */
  x: number;
  /** The y component. */
  y: number;
  /** The Euclidean length. */
  length(): number;
  /** The squared length (no square root). */
  lengthSquared(): number;
  /** The dot product. */
  dot(v: DecoPoint): number;
  /** Scales this vector to length 1, in place, and returns it; the zero vector stays zero. */
  normalize(): this;
  /** The z component of the 3D cross product (x, y, 0) × (v.x, v.y, 0): a number. */
  cross(v: DecoPoint): number;
  /** "(x, y)". */
  toString(): string;
}

/** A 3D vector. `new Vector3(x, y, z)`, or `new Vector3(v)` to copy; missing components are 0. */
declare class Vector3 {
  /** A vector from components, 0 where missing. */
  constructor(x?: number, y?: number, z?: number);
  /** A copy of another vector (z is 0 when it has none). */
  constructor(v: DecoPoint);
  /** The x component. */
  x: number;
  /** The y component. */
  y: number;
  /** The z component. */
  z: number;
  /** The Euclidean length. */
  length(): number;
  /** The squared length (no square root). */
  lengthSquared(): number;
  /** The dot product. */
  dot(v: DecoPoint): number;
  /** Scales this vector to length 1, in place, and returns it; the zero vector stays zero. */
  normalize(): this;
  /** The cross product this × v, a new Vector3. */
  cross(v: DecoPoint): Vector3;
  /** "(x, y, z)". */
  toString(): string;
}

/** A 4D vector (e.g. an RGBA colour). `new Vector4(x, y, z, w)`, or `new Vector4(v)` to copy. */
declare class Vector4 {
  /** A vector from components, 0 where missing. */
  constructor(x?: number, y?: number, z?: number, w?: number);
  /** A copy of another vector (missing components are 0). */
  constructor(v: DecoPoint & { w?: number });
  /** The x component. */
  x: number;
  /** The y component. */
  y: number;
  /** The z component. */
  z: number;
  /** The w component. */
  w: number;
  /** The Euclidean length. */
  length(): number;
  /** The squared length (no square root). */
  lengthSquared(): number;
  /** The dot product. */
  dot(v: DecoPoint & { w?: number }): number;
  /** The cross product of the xyz parts, w = 0 (a direction). */
  cross(v: DecoPoint): Vector4;
  /** Scales this vector to length 1, in place, and returns it; the zero vector stays zero. */
  normalize(): this;
  /** "(x, y, z, w)". */
  toString(): string;
}

// ---------------------------------------------------------------------------------------------
// Frames (paper Appendix B): a position and orientation, the columns right, heading, up and
// position of an affine 4×4 matrix. The heading is the frame's (0, 1, 0), up its (0, 0, 1).
// Frame2 (also Frame2d) and Frame3 are one type; they differ only in the vectors they return.
// Mutating methods return the frame itself, so calls chain.

/** The methods shared by Frame2 and Frame3; V is the vector type they return. */
interface DecoFrame<V> {
  /** Right (the frame's x axis), x component. */
  rx: number;
  /** Right, y component. */
  ry: number;
  /** Right, z component. */
  rz: number;
  /** Heading (the frame's y axis), x component. */
  hx: number;
  /** Heading, y component. */
  hy: number;
  /** Heading, z component. */
  hz: number;
  /** Up (the frame's z axis), x component. */
  ux: number;
  /** Up, y component. */
  uy: number;
  /** Up, z component. */
  uz: number;
  /** Position, x. */
  px: number;
  /** Position, y. */
  py: number;
  /** Position, z. */
  pz: number;

  /** Back to the identity frame. */
  reset(): this;
  /** A new frame of the same type, equal to this one. */
  copy(): this;
  /** Moves the position by (x, y, z) along the frame's own axes. */
  translate(x: number, y?: number, z?: number): this;
  /** Moves the position by a vector along the frame's own axes. */
  translate(v: DecoPoint): this;
  /** Moves the position `distance` along the heading (times its length). */
  advance(distance: number): this;
  /** Sets the position, in the parent's coordinates. */
  setPosition(x: number, y?: number, z?: number): this;
  /** Sets the position from a vector. */
  setPosition(v: DecoPoint): this;
  /** Turns the frame so that the heading points along (x, y, z), keeping up where possible and the axes' lengths. */
  setHeading(x: number, y?: number, z?: number): this;
  /** Turns the frame so that the heading points along a vector. */
  setHeading(v: DecoPoint): this;
  /** Turns the frame so that up points along (x, y, z), keeping the heading where possible. */
  setUp(x: number, y?: number, z?: number): this;
  /** Turns the frame so that up points along a vector. */
  setUp(v: DecoPoint): this;
  /** Turns the frame so that right points along (x, y, z), keeping up where possible. */
  setRight(x: number, y?: number, z?: number): this;
  /** Turns the frame so that right points along a vector. */
  setRight(v: DecoPoint): this;
  /** Sets the lengths of all three axes to s (negative mirrors). */
  setSize(s: number): this;
  /** Sets the lengths of right and heading (and up, if given; else up keeps its length). */
  setSize(sx: number, sy: number, sz?: number): this;
  /** Sets the axes' lengths from a vector (z kept when the vector has none). */
  setSize(v: DecoPoint): this;
  /** Multiplies all three axes by s. */
  scale(s: number): this;
  /** Multiplies right by sx, heading by sy and up by sz (default 1): scales in the frame's own coordinates. */
  scale(sx: number, sy: number, sz?: number): this;
  /** Multiplies the axes by a vector's x, y and z (default 1). */
  scale(v: DecoPoint): this;

  /** The position, a new vector. */
  position(): V;
  /** The heading's direction, a unit vector. */
  heading(): V;
  /** The up direction, a unit vector. */
  up(): V;
  /** The right direction, a unit vector. */
  right(): V;
  /** The lengths of right, heading and up. */
  size(): V;

  /** Turns the frame by `angle` degrees about its own z axis, around its own origin, with Flash's Deco's sign: the heading (0, 1) turns to (sin a, cos a), from +y towards +x (clockwise with y up); `rotateDeg(Math.atan2(d.x, d.y) * 180 / Math.PI)` heads along d. */
  rotateDeg(angle: number): this;
  /** Turns the frame by `angle` degrees about the line through `point` (parent coordinates) along `axis` (default (0, 0, 1)), clockwise seen from the axis's tip (about (0, 0, 1) as rotateDeg(angle)). */
  rotateDeg(angle: number, point: DecoPoint, axis?: DecoPoint): this;
  /** Turns about the frame's own x axis (1, 0, 0), in degrees, by the right-hand rule: positive pitches the heading up towards up. */
  rotatePitch(angle: number): this;
  /** Turns about the frame's own z axis (0, 0, 1), in degrees: rotateDeg(angle), positive to the right. */
  rotateYaw(angle: number): this;
  /** Turns about the frame's own y axis (0, 1, 0), in degrees, by the right-hand rule: positive lowers the right axis. */
  rotateRoll(angle: number): this;
  /** Turns the heading towards `point` by at most `|maxAngle|` degrees, rotating the frame about its position around heading × (point − position) (a point straight behind: about up); with the heading and the direction both at z = 0, about the z axis as in the paper's 2D rule. */
  rotateTowards(point: DecoPoint, maxAngle: number): this;
  /** Adds (x, y) to the heading vector, keeping its length; right follows, up stays (0, 0, 1). */
  addToHeading(x: number, y: number): this;
  /** Adds a vector to the heading vector, keeping its length. */
  addToHeading(v: DecoPoint): this;

  /** Frame coordinates → parent coordinates of a point (the position is added). */
  applyToPoint(x: number, y?: number, z?: number): V;
  /** Frame coordinates → parent coordinates of a point given as a vector. */
  applyToPoint(p: DecoPoint): V;
  /** Frame coordinates → parent coordinates of a direction (the position is not added). */
  applyToVector(x: number, y?: number, z?: number): V;
  /** Frame coordinates → parent coordinates of a direction given as a vector. */
  applyToVector(v: DecoPoint): V;
  /** Parent coordinates → frame coordinates of a point (a singular frame maps everything to the origin). */
  toLocalCoords(x: number, y?: number, z?: number): V;
  /** Parent coordinates → frame coordinates of a point given as a vector. */
  toLocalCoords(p: DecoPoint): V;
  /** The inverse frame, a new frame. */
  inverse(): this;
  /** this * frame: the matrix product (apply `frame`, then this), a new frame; also written `this * frame`. */
  multiply(frame: DecoFrame<any>): this;
  /** "Frame2(right (…), heading (…), up (…), position (…))". */
  toString(): string;
}

/** A frame in the plane; its methods return Vector2s. `new Frame2()` is the identity, `new Frame2(f)` a copy. */
interface Frame2 extends DecoFrame<Vector2> {}
/** The constructor of Frame2 (also available as Frame2d; `new Frame2d` without parentheses works too). */
interface Frame2Constructor {
  /** The identity frame, or a copy of `frame`. */
  new (frame?: DecoFrame<any>): Frame2;
  readonly prototype: Frame2;
}
/** A 2D frame: position and orientation in the plane (the paper's Frame2). */
declare const Frame2: Frame2Constructor;
/** Frame2d is another name for Frame2. */
type Frame2d = Frame2;
/** Frame2d is another name for Frame2. */
declare const Frame2d: Frame2Constructor;

/** A frame in space; its methods return Vector3s. `new Frame3()` is the identity, `new Frame3(f)` a copy. */
interface Frame3 extends DecoFrame<Vector3> {}
/** The constructor of Frame3. */
interface Frame3Constructor {
  /** The identity frame, or a copy of `frame`. */
  new (frame?: DecoFrame<any>): Frame3;
  readonly prototype: Frame3;
}
/** A 3D frame: position and orientation in space. */
declare const Frame3: Frame3Constructor;

/** Either kind of frame. */
type DecoAnyFrame = Frame2 | Frame3;

// ---------------------------------------------------------------------------------------------
// RenderAPI (paper Appendix D, Section 7.2; docs/scriptal-api.md "RenderAPI additions").
// Coordinates are local to the current transform; a primitive without a point or frame sits
// at its origin.

/** The renderer a module's render receives (also the global `RenderAPI`). */
interface DecoRenderAPI {
  /** The line from (0, 0) to (0, 1). */
  Line(): void;
  /** The line from the frame's origin to its (0, 1) point. */
  Line(frame: DecoAnyFrame): void;
  /** The line between two points, or two frames' origins. */
  Line(a: DecoPoint | DecoAnyFrame, b: DecoPoint | DecoAnyFrame): void;
  /** The line from (x1, y1) to (x2, y2). */
  Line(x1: number, y1: number, x2: number, y2: number): void;
  /** The line from (x1, y1, z1) to (x2, y2, z2); z is projected away in 2D output. */
  Line(x1: number, y1: number, z1: number, x2: number, y2: number, z2: number): void;

  /** The circle of radius 1 around the origin. */
  Circle(): void;
  /** The circle of `radius` around the origin. */
  Circle(radius: number): void;
  /** The circle of `radius` around a point, or in a frame (a scaled frame gives an ellipse). */
  Circle(at: DecoPoint | DecoAnyFrame, radius: number): void;
  /** The circle of `radius` around (x, y, z). */
  Circle(x: number, y: number, z: number, radius: number): void;

  /** A dot (as wide as the line width, in the stroke colour) at a point or a frame's origin. */
  Point(at: DecoPoint | DecoAnyFrame): void;
  /** A dot at (x, y[, z]). */
  Point(x: number, y: number, z?: number): void;

  /** A closed polygon through the points (or the first `count` of them), stroked and filled. */
  Polygon(points: ArrayLike<DecoPoint | DecoAnyFrame>, count?: number): void;

  /** An arc from the origin with its centre at (radius, 0), through `angle` degrees; positive angles leave along +y (clockwise with y up). */
  Arc(radius: number, angle: number): void;

  /** The cubic from frame1's origin (leaving along its heading) to frame2's origin (arriving along its heading), the part [mint, maxt]. */
  Bezier(frame1: DecoAnyFrame, frame2: DecoAnyFrame, mint?: number, maxt?: number): void;
  /** The cubic Bézier with control points p1…p4, the part [mint, maxt] (default [0, 1]). */
  Bezier(p1: DecoPoint, p2: DecoPoint, p3: DecoPoint, p4: DecoPoint, mint?: number, maxt?: number): void;

  /** Moves the origin by (x, y, z) along the axes of the parent (unrotated, unscaled). */
  translate(x: number, y?: number, z?: number): void;
  /** Moves the origin by a vector along the axes of the parent. */
  translate(v: DecoPoint): void;
  /** Moves the origin by (x, y, z) along the current, rotated and scaled axes. */
  translateRel(x: number, y?: number, z?: number): void;
  /** Moves the origin by a vector along the current axes. */
  translateRel(v: DecoPoint): void;
  /** Scales everything drawn after it by s. */
  scale(s: number): void;
  /** Scales by sx, sy (and sz, default 1). */
  scale(sx: number, sy: number, sz?: number): void;
  /** Scales by a vector's components (z default 1). */
  scale(v: DecoPoint): void;
  /** Turns by `degrees` about the z axis with Frame.rotateDeg's sign: (0, 1) turns to (sin a, cos a), clockwise with y up. */
  rotate(degrees: number): void;
  /** Turns by `degrees` about the axis (ax, ay, az), clockwise seen from the axis's tip (rotate(a, 0, 0, 1) is rotate(a)). */
  rotate(degrees: number, ax: number, ay: number, az: number): void;
  /** Multiplies the frame onto the current transform (it persists: use pushMatrix/popMatrix). */
  setFrame(frame: DecoAnyFrame): void;
  /** The current transform, as a new Frame2. */
  getFrame(): Frame2;
  /** Resets the current transform to scene coordinates. */
  loadIdentity(): void;
  /** Saves the current transform. */
  pushMatrix(): void;
  /** Restores the transform saved by the matching pushMatrix. */
  popMatrix(): void;

  /** Sets the stroke or fill colour, components in [0, 1], alpha default 1. */
  Color(kind: DecoConstant, r: number, g: number, b: number, alpha?: number): void;
  /** Sets the stroke or fill colour from a vector's x, y, z. */
  Color(kind: DecoConstant, rgb: DecoPoint, alpha?: number): void;
  /** Sets the stroke and the fill colour (Color without a kind). Four numbers are (kind, r, g, b) when the first is kStrokeColor or kFillColor (0 or 1), else (r, g, b, alpha). */
  Color(r: number, g: number, b: number, alpha?: number): void;
  /** Sets the stroke and the fill colour from a vector's x, y, z. */
  Color(rgb: DecoPoint, alpha?: number): void;
  /** The stroke width in output pixels (not scaled by transforms). */
  lineWidth(width: number): void;
  /** The scene window, as Engine.setSceneBBox (paper Appendix D lists it on the RenderAPI too). */
  setSceneBBox(minx: number, maxx: number, miny: number, maxy: number, minz?: number, maxz?: number): void;

  /** Sets a renderer parameter (kRenderID, kRenderOrder, kGeometryID, …); accepted, most have no effect in the headless host. */
  setParameter(type: DecoConstant, value?: number | string | boolean | object): void;
  /** `setParameter(kRenderOrder, kRenderBelow | kRenderAbove, group)`: drawn just below / above the modules of kRenderID `group`. */
  setParameter(type: DecoConstant, order: DecoConstant, group: number): void;
  /** Reads a renderer parameter: kRenderAPIname ("Flash"; "OpenDeco" in a pattern fill) always; in a pattern fill (deco fill) also the fill's, see DecoFillParameters. */
  getParameter(type: DecoConstant): any;
  /** A host command, passed to the host: kCommandNewGroup is an undo point (a new undo step starts); kCommandNextFrame[, kEmptyFrame] ends the current timeline frame (the next starts as a copy of it, or empty); kpsStartTask takes a fraction. */
  command(which: DecoConstant, ...args: any[]): void;

  /** Section 7.2: 1 if the instance with this identity exists (and has been drawn here), else 0 and the calls up to endInstantiate define it. */
  instantiate(...id: (string | number)[]): number;
  /** The paper's spelling of instantiate. */
  Instantiate(...id: (string | number)[]): number;
  /** Ends the definition that instantiate started. */
  endInstantiate(): void;
  /** True if an instance of this name has been defined. */
  instanceExists(name: string): boolean;
  /** Starts defining the named instance (the calls up to endInstance; it is also drawn this once). */
  defineInstance(name: string): void;
  /** Ends the definition that defineInstance started. */
  endInstance(): void;
  /** Draws the named instance at the current transform. */
  drawInstance(name: string): void;
  /** Forgets the named instance, so that it can be defined again. */
  deleteInstance(name: string): void;

  /**
   * Appendix G: the generalized cylinder from p1 to p2 — p1's contour (else p2's, else a unit
   * circle) swept along the Bézier of the two frames (p1's origin through its (0,1,0) and p2's
   * (0,-1,0) to p2's origin), morphing into p2's contour, scaled by p1's profiles; one mesh of N
   * triangle strips (N the profiles' segments) with normals. Errors name the rule: a contour of
   * zero length, profiles of different counts; a NaN frame is dropped with a warning (an error
   * with --strict).
   */
  genCylinder(p1: GenCylPoint, p2: GenCylPoint): void;
  /** Light `index` (0 … 7; another index is a RangeError): the scene's, the last setLight of an index holds for the frame. A scene with a light is shaded. */
  setLight(index: number, light: Light): void;
  /** The material of the faces drawn from now on: kFront (the side the normals point to), kBack or kFrontAndBack; null goes back to the fill colour. */
  setMaterial(face: DecoConstant, material: Material | null): void;
}

/** A colour for Light and Material: a vector (x, y, z = r, g, b; w = alpha) or an array [r, g, b, a?]. */
type DecoColor = Vector3 | Vector4 | ArrayLike<number>;

/**
 * Appendix G.1: a contour or profile curve in the plane z = 0 — lines, cubic Béziers and arcs
 * added one after the other, tessellated into segments of even length (each primitive its own
 * count or a share of the curve's total by length; corners between primitives are kept).
 */
declare class Curve {
  constructor();
  /** A line from the end of the curve to a point (a frame's origin). */
  addLine(to: DecoPoint | DecoAnyFrame): this;
  /** A line from p1 to p2. */
  addLine(p1: DecoPoint | DecoAnyFrame, p2: DecoPoint | DecoAnyFrame): this;
  /** The cubic from frame1's origin through its (0, 1) and frame2's (0, -1) to its origin (Listing 5). */
  addBezier(frame1: DecoAnyFrame, frame2: DecoAnyFrame): this;
  /** The cubic Bézier with control points p1…p4. */
  addBezier(p1: DecoPoint, p2: DecoPoint, p3: DecoPoint, p4: DecoPoint): this;
  /** An arc from the end of the curve along its end tangent, as RenderAPI.Arc (the centre `radius` to the right; a negative radius and angle turn left). */
  addArc(radius: number, angle: number): this;
  /** The circle about the origin from (radius, 0) counter-clockwise (default radius 1). */
  addCircle(radius?: number): this;
  /** setNumSegments(index, n): primitive `index` (in the order added) gets n segments (Appendix G.3). */
  setNumSegments(index: number, segments: number): this;
  /** setNumSegments(n): the curve's total (default 16), shared by length among the primitives without their own count. */
  setNumSegments(total: number): this;
  /** How many primitives were added. */
  primitiveCount(): number;
}

/** Appendix G: a control point of a generalized cylinder — a frame (copied), a contour and profiles. */
declare class GenCylPoint {
  constructor(frame?: DecoAnyFrame);
  /** The control point's frame (a Frame3 copy of the one given). */
  frame: Frame3;
  contour: Curve | null;
  profiles: { curve: Curve; distance: number }[];
  setFrame(frame: DecoAnyFrame): this;
  getFrame(): Frame3;
  /** The cross-section, in the frame's right (x) and up (y) axes; null: none. */
  setContour(contour: Curve | null): this;
  /** A profile from (start radius, 0) to (end radius, y) along the axis to the next point, at a normalized distance along the contour (0 … 1, default 0). */
  addProfile(profile: Curve, distance?: number): this;
  clearProfiles(): this;
}

/** OpenGL-style light for RenderAPI.setLight: directional (the default, shining down -z) or a point light. */
declare class Light {
  constructor();
  /** A directional light shining along (x, y, z). */
  setDirection(x: number, y: number, z?: number): this;
  setDirection(direction: DecoPoint): this;
  /** A point light at (x, y, z) (in the coordinates current at setLight). */
  setPosition(x: number, y: number, z?: number): this;
  setPosition(position: DecoPoint): this;
  /** Default black. */
  setAmbient(color: DecoColor): this;
  /** Default white. */
  setDiffuse(color: DecoColor): this;
  /** Default white. */
  setSpecular(color: DecoColor): this;
  /** A point light fades by 1 / (constant + linear d + quadratic d²); default (1, 0, 0). */
  setAttenuation(constant: number, linear?: number, quadratic?: number): this;
}

/** OpenGL-style material for RenderAPI.setMaterial; the defaults are glMaterial's. */
declare class Material {
  constructor();
  /** Default (0.2, 0.2, 0.2). */
  setAmbient(color: DecoColor): this;
  /** Default (0.8, 0.8, 0.8); its alpha is the opacity. */
  setDiffuse(color: DecoColor): this;
  /** Default black. */
  setSpecular(color: DecoColor): this;
  /** Default black. */
  setEmission(color: DecoColor): this;
  /** The specular exponent, 0 … 128 (default 0). */
  setShininess(exponent: number): this;
}
/**
 * The engine's renderer; top-level code may draw through it too (replayed at every render pass).
 * In a pattern fill (deco fill; src/script/js/pattern_fill.js) the scene is the fill area in pixels,
 * y down, origin at its top-left corner (0…kpsSize), and getParameter answers (fresh copies):
 * kpsSize / kpsVisibleSize, kpsOrigin / kpsVisibleOrigin (Vector2), kpsPattern (the pattern, an Image,
 * the same object each time), kpsSelectedPaths (Geometry[], from --path), kpsForegroundColor ({r, g, b}),
 * kpsUseOpenGL (0), kUpdatedBoundingBox ([min, max] of the area).
 */
declare const RenderAPI: DecoRenderAPI;

/**
 * Image (paper Appendix F; src/script/js/image.js): a PNG (8- or 16-bit) or TGA image, and the pattern of a fill.
 * render(api) draws it CENTRED on the api's origin, one pixel per unit, rows along local +y, after sending its
 * kpsColorBlendMode (default kpsBlendMultiply: the fill colour multiplies its pixels; white or no Color leaves
 * them) and kpsPatternBlendMode (default kpsBlendNormal: how it composites onto the layer).
 */
declare class Image {
  /** An empty image, or the file loaded (relative to the scriptal). */
  constructor(file?: string);
  /** Loads a PNG or TGA file (relative to the scriptal); returns this image. Throws naming the file. */
  load(file: string): this;
  /** Writes 8-bit PNG or TGA by the extension (relative to the scriptal), atomically. */
  save(file: string): void;
  /** The size in pixels, a new Vector2. */
  getSize(): Vector2;
  /** kpsSize: the size (a new Vector2); kpsColorBlendMode / kpsPatternBlendMode: the kpsBlend constant. */
  getParameter(type: DecoConstant): Vector2 | number;
  /** kpsColorBlendMode or kpsPatternBlendMode to one of the 27 kpsBlend constants (or its name); anything else throws. */
  setParameter(type: DecoConstant, mode: DecoConstant): void;
  /** Draws the image centred on the api's current origin (see above). */
  render(api: DecoRenderAPI): void;
}


/**
 * The Collision environment's own methods (Engine.addEnvironment("Collision"), paper Section
 * 4.4; src/env/collision_environment.h). The object is also a RenderAPI: a module draws its
 * shape into it (this.render(environment[, 1])), then asks. Touching another module's shape
 * counts as a collision, except where two lines meet end to end (a branch and its parent).
 */
interface DecoCollisionMethods {
  /**
   * Whether what the module just drew collides with other modules' shapes, obstacles, the
   * boundary or (kGrowGrid 0) the scene box; the shapes are stored unless kDontAddGeometry.
   * `module` defaults to the module being called; `ignore` leaves out another module's shapes
   * (the parent), a list of ids tests against those obstacles only ("boundary": the boundary).
   */
  collides(module?: DecoModule | null, ignore?: DecoModule | string[] | null, flag?: DecoConstant): boolean;
  /** Stores a Geometry's outlines as an obstacle (id "obstacle"): walls, not solid regions; id "boundary" sets the boundary region. */
  addObstacle(geometry: Geometry, flagOrId?: DecoConstant, id?: string): void;
  /** The region shapes must stay inside (even-odd over its closed outlines), from a Geometry or a shape file; kBoundaryOutside: must stay outside. */
  setBoundary(geometry: Geometry | string, flag?: DecoConstant): void;
  /** Forgets every stored shape, obstacle, the boundary and pending delayed queries. */
  reset(): void;
  /** Right after the module drew into the environment: 1 when that drawing collides, else 0 (collides() as a number; the drawing is stored). */
  query(): number;
  /** What is stored: {shapes, modules, obstacles}. */
  query(what: "stored"): { shapes: number; modules: number; obstacles: number };
}

/**
 * The Stroke environment's own methods (Engine.addEnvironment("Stroke");
 * src/env/stroke_environment.h, docs/scriptal-api.md "Stroke"): art bent along a path, as an
 * art brush draws it. Errors name the method.
 */
interface DecoStrokeMethods {
  /**
   * The path: points (z ignored) or a Geometry's outline, smoothed into cubic Béziers that pass
   * within `tolerance` scene units of every point (default 0: through every point).
   */
  setPath(points: (Vector2 | Vector3)[] | Geometry, tolerance?: number): void;
  /**
   * The art: its bounding box's left edge goes to the path's start, its right edge to the end
   * (x ↦ arc length), its middle line onto the path and y along the normal (left of travel),
   * its height scaled to the width.
   */
  setArt(art: Geometry): void;
  /**
   * The width profile: x the fraction of the length in [0, 1] (not decreasing), y the width in
   * scene units (the art's full height), linear in between; or one constant width. Without it
   * (or with []) the art keeps its proportions.
   */
  setWidth(profile: (Vector2 | Vector3)[] | number): void;
  /** Draws the bent art through api.Polygon / Line / Point (and Color, lineWidth for the art's own style). */
  render(api: DecoRenderAPI): void;
  /** The smoothed path: its length and its cubics, four Vector2 each. */
  query(): { length: number; segments: Vector2[][] };
}

// ---------------------------------------------------------------------------------------------
// Environments (paper Section 6): Environment<Name> objects made by Engine.addEnvironment.

/** An item of an environment's menu (getMenu). */
interface DecoEnvironmentMenuItem {
  type: "integer" | "float" | "vector" | "boolean" | "string" | "divider" | "choice";
  name: string;
  label: string;
  unit: string;
  /** A "choice" (drop-down) holds the 1-based number of its entry in `choices`. */
  value: any;
  /** Numbers bounding the value when min < max. */
  min: any;
  max: any;
  step: any;
  /** A drop-down's entries. */
  choices: string[];
  /** Digits shown after the decimal point; -1 when unspecified. */
  precision: number;
}

/**
 * An environment: a RenderAPI whose primitives go to the environment (a module's
 * `render(environment, 1)` sends its shape), plus queries. Values cross as numbers, booleans,
 * strings, vectors, frames, modules (the same objects come back), arrays and any other object.
 * The environment's own methods (e.g. EnvironmentCollision.collides) are added by name.
 */
interface DecoEnvironment extends DecoRenderAPI {
  /** Section 6.1: name/value pairs come back as an object, a single value as itself. */
  query(...params: any[]): any;
  /** A query whose answer is dropped. */
  send(...params: any[]): void;
  /**
   * Section 6.2: the environment answers once it has all the queries of the pass (or when it
   * decides) by calling object[methodName](...methodParams or its own arguments).
   */
  delayedQuery(envParams: any, object: object, methodName: string, ...methodParams: any[]): void;
  /** Section 8.1: the environment's parameters. */
  getMenu(): DecoEnvironmentMenuItem[];
  setParamValue(name: string, value: any): boolean;
  /** Serves the environment pass for modules without their own environment<Name> method. */
  commonQuery?(module: DecoModule, engine: DecoEngine): DecoCallResult;
  /** This environment's own prototype (the paper assigns commonQuery through it). */
  prototype: any;
  [method: string]: any;
}

// ---------------------------------------------------------------------------------------------
// Modules (paper Sections 4.1, 7): any object added with Engine.addModule.

/** A module: an object with any of these optional members, plus its own state. */
interface DecoModule {
  /** If present, applied before render (kApplyFrame / kModuleApplyFrame), so render draws in the frame. */
  frame?: DecoAnyFrame;
  /** Called once per simulation step; may change the module, add and remove modules. */
  produce?(engine: DecoEngine): DecoCallResult;
  /** Called in every render pass (see kIncrementalRender); draws the module through `api`. */
  render?(api: DecoRenderAPI, byEnvironment?: number): DecoCallResult;
  /**
   * environment<Name>(engine, environment): called after each produce pass for each environment
   * (Name = its object name without "Environment"), with the module's frame applied to the
   * environment; kDontCallAgain stops the calls for that environment.
   */
  [environmentMethod: `environment${string}`]: ((engine: DecoEngine, environment: DecoEnvironment) => DecoCallResult);
}

// ---------------------------------------------------------------------------------------------
// Engine (paper Appendix A; docs/scriptal-api.md "Engine additions"), also called System.

/** The procedural engine. */
interface DecoEngine {
  /** Adds a module at the end of the list (or after its creator under kKeepInPlace) and returns it. */
  addModule<M extends object>(module: M): M;
  /** Removes a module and its connections in every Topology; removing one twice is harmless. During a produce pass, a module removing itself (once a Topology is used), or any module while a Topology has kDelayedUpdates on, leaves at the end of the pass. */
  removeModule(module: object): void;
  /** Removes every module. */
  clearModules(): void;
  /** True if the module's produce has run in this step, or it was created in this step (and will not run). */
  moduleProcessed(module: object): boolean;
  /** Ends the current produce or render pass: the modules after this one are skipped. */
  stopPass(): void;
  /** Sets an engine parameter (kApplyFrame, kInsertModule, kIncrementalRender, kNumSimulationSteps, …). */
  setParameter(type: DecoConstant, value: DecoConstant): void;
  /** Registers a topology and a pair of labels for kUpdateTopology (registering the same triple twice counts once). */
  setParameter(type: DecoConstant, topology: DecoTopology, parentLabel: DecoLabel, childLabel: DecoLabel): void;
  /** Reads an engine parameter. */
  getParameter(type: DecoConstant): number;
  /** Sets a module parameter (kModuleApplyFrame, kModuleSaveRenderCalls, kModuleProcessed, kModuleDontUndo). */
  setModuleParameter(module: object, type: DecoConstant, value: DecoConstant): void;
  /** setModuleParameter(m, kCall, kProduce | kRender, 1 | 0): switches the module's produce or render on or off. */
  setModuleParameter(module: object, type: DecoConstant, method: DecoConstant, enabled: DecoConstant): void;
  /** Reads a module parameter. */
  getModuleParameter(module: object, type: DecoConstant): number;
  /** getModuleParameter(m, kCall, kProduce | kRender): 1 if that method is switched on. */
  getModuleParameter(module: object, type: DecoConstant, method: DecoConstant): number;
  /** Declares the scene's window in scene units (what the output shows). */
  setSceneBBox(minx: number, maxx: number, miny: number, maxy: number, minz?: number, maxz?: number): void;
  /** Runs one produce pass (for a scriptal that steps itself). */
  produce(): void;
  /** Runs one render pass into the engine's RenderAPI. */
  render(api?: DecoRenderAPI): void;
  /**
   * Loads the environment `name` (paper Section 6): a built-in, else libdeco-env-<name>.so from
   * the scriptal's folder, DECO_ENV_PATH or <prefix>/lib/opendeco/environments. Defines the global
   * `objectName` (default "Environment" + name) and returns it. `flag`: kEnvDontProcessEvents,
   * or the paper's sendMouseEvents (a boolean); it may also be the second argument.
   */
  addEnvironment(name: string, objectName?: string, flag?: number | boolean): DecoEnvironment;
  addEnvironment(name: string, flag: number | boolean): DecoEnvironment;
  /**
   * `Engine.evalFile("_Deco Menu.jsx")` (any folder) is answered by OpenDeco itself, no file read:
   * it reads the global `decoMenu` into menu panels bound to the fields of `modelParameters`,
   * gives those fields the host's preset values (`deco run --set NAME=VALUE`), and sets
   * `previewParameters`, `restart` and `skipRun` as Photoshop's dialog did (see decoMenu).
   */
  evalFile(name: "_Deco Menu.jsx"): void;
  /** Evaluates another script (relative to this one) in the same global scope, then calls its `<name>Initialize(...args)` (a name like `my-lib` may be spelled `myLibInitialize`) if defined and returns its result. */
  evalFile(name: string, ...initArgs: any[]): any;
  /**
   * Defines the scriptal's menu (paper Section 8.1), replacing the one made before: pairs of an
   * owner — a class name (its static variables: `"Initial"` for `Initial.iangle`) or an object
   * (its fields) — and a menu `[title, item, …]`. The same owner may come twice (two panels).
   * Each variable gets its item's initial value, or the host's preset for it. After a change in
   * the host, the owner's `variableUpdated(name)` is called (a static function of the class, or
   * the object's method) with `this` the owner.
   */
  makeMenu(...ownersAndMenus: (string | object | DecoMenu)[]): void;
  /** Writes its arguments, joined, as one line to the log. */
  message(...parts: any[]): void;
  /** Writes its arguments, joined, as a warning. */
  warning(...parts: any[]): void;
  /** Stops the run with its arguments, joined, as the error message. */
  error(...parts: any[]): never;
  /** The next number in [0, 1) of the engine's generator (the one Math.random uses); with a seed, reseeds first. */
  rand(seed?: number): number;
  /** Loads an .svg or .obj file (relative to the scriptal) into a new Geometry. */
  loadGeometry(filename: string): Geometry;
  /**
   * Exposes a geometry the host may supply or replace (paper Section 8.2). `target` is a Geometry
   * (the host replaces its content) or a callback — a function or the name of a global function —
   * that the host calls with the Geometry; the first exposed geometry is the obstacle, the shape
   * the user clicked into (`deco run --boundary FILE`). The third argument is a default Geometry
   * or the name of an enable callback (an optional symbol).
   */
  exposeGeometry(label: string, target: Geometry | string | ((geometry: Geometry) => void), extra?: Geometry | string): void;
  /**
   * The initial object (docs/scriptal-api.md "Engine additions"): not a module; the host runs its
   * `produce(engine)` at the start of every interaction — each stroke (pointer down) and each
   * click into a shape — where it typically adds the interaction's first module. null removes it.
   */
  setInitialObject(obj: { produce(engine: DecoEngine): any } | null): void;
  /** Defines the global `objectName` (default: `name`) as a new user object of that kind and returns it; this host has "MeshLoader". */
  loadUserObject(name: "MeshLoader", objectName?: string): DecoMeshLoader;
  loadUserObject(name: string, objectName?: string): object;
}
/** The procedural engine. */
declare const Engine: DecoEngine;
/** Another name for Engine. */
declare const System: DecoEngine;

// ---------------------------------------------------------------------------------------------
// Topology (paper Section 5.1): labelled one-way connections m1 → m2; per module and label a
// cyclic ordered array of neighbours. Modules must be in the engine (a TypeError otherwise).

/** A connection label: an integer or a string (1 and "1" are different labels). */
type DecoLabel = number | string;

/** A topology: the global `Topology`, or one made with `new Topology`. */
interface DecoTopology {
  /** Appends m2 to m1's array under label (= addLast). */
  add(m1: object, label: DecoLabel, m2: object): void;
  /** Puts m2 first in m1's array. */
  addFirst(m1: object, label: DecoLabel, m2: object): void;
  /** Appends m2 to m1's array. */
  addLast(m1: object, label: DecoLabel, m2: object): void;
  /** Puts m2 just before m1's neighbour `existing` (an error if it is not there). */
  addBefore(m1: object, label: DecoLabel, existing: object, m2: object): void;
  /** Puts m2 just after m1's neighbour `existing` (an error if it is not there). */
  addAfter(m1: object, label: DecoLabel, existing: object, m2: object): void;
  /** Replaces m1's whole array: setAll(m1, label, m2, m3, …) or setAll(m1, label, [m2, m3, …]); none removes it. */
  setAll(m1: object, label: DecoLabel, ...neighbours: object[]): void;
  setAll(m1: object, label: DecoLabel, neighbours: object[]): void;
  /** Removes m1's outgoing connections: all of them, those under label, or the first to m2. */
  remove(m1: object, label?: DecoLabel, m2?: object): void;
  /** Puts newModule in oldModule's place in m1's array (an error if oldModule is not there). */
  replace(m1: object, label: DecoLabel, oldModule: object, newModule: object): void;
  /** moduleTo takes moduleFrom's place in every array, and gets moduleFrom's arrays appended to its own; moduleFrom is left with none. */
  move(moduleTo: object, moduleFrom: object): void;
  /** The first neighbour (= getFirst), or undefined. */
  get(m1: object, label: DecoLabel): any;
  getFirst(m1: object, label: DecoLabel): any;
  getLast(m1: object, label: DecoLabel): any;
  /** The neighbour before m2 in m1's cyclic array (m2 must be there). */
  getPrevious(m1: object, label: DecoLabel, m2: object): any;
  /** The neighbour after m2 in m1's cyclic array (m2 must be there). */
  getNext(m1: object, label: DecoLabel, m2: object): any;
  /** A fresh array of m1's neighbours under label (empty if none). */
  getAll(m1: object, label: DecoLabel): any[];
  isConnected(m1: object, label: DecoLabel, m2: object): boolean;
  /** The same queries of the topology as it was at the start of the produce pass. */
  getOld(m1: object, label: DecoLabel): any;
  getFirstOld(m1: object, label: DecoLabel): any;
  getLastOld(m1: object, label: DecoLabel): any;
  getPreviousOld(m1: object, label: DecoLabel, m2: object): any;
  getNextOld(m1: object, label: DecoLabel, m2: object): any;
  getAllOld(m1: object, label: DecoLabel): any[];
  isConnectedOld(m1: object, label: DecoLabel, m2: object): boolean;
  /** setParameter(kDelayedUpdates, 1 | 0); turning it off applies the recorded changes. */
  setParameter(type: DecoConstant, value: DecoConstant): void;
  /** getParameter(kDelayedUpdates): 1 or 0. */
  getParameter(type: DecoConstant): number;
}
/** The global topology of the paper, and the constructor of others (`new Topology`). */
declare const Topology: DecoTopology & { new (): DecoTopology; prototype: DecoTopology };
// Geometry (paper Appendix E): a container of primitives, rendered into any RenderAPI.

declare class Geometry {
  /** An empty geometry, or a deep copy of `other`. */
  constructor(other?: Geometry);
  /** Loads an .svg (user units, y down; closed subpaths become polygons) or .obj file, relative to the scriptal; returns this. */
  load(filename: string): this;
  /** A line from the frame's origin to its (0, 1). */
  addLineStrip(frame: Frame2 | Frame3): void;
  /** A line between two points. */
  addLineStrip(p1: DecoPoint | Frame2 | Frame3, p2: DecoPoint | Frame2 | Frame3): void;
  /** A polyline through the points (at least two). */
  addLineStrip(points: Array<DecoPoint | Frame2 | Frame3>): void;
  /** A cubic Bézier between two frames (their origins, leaving along the first heading, arriving along the second). */
  addBezier(frame1: Frame2 | Frame3, frame2: Frame2 | Frame3, mint?: number, maxt?: number): void;
  /** A cubic Bézier by its four control points. */
  addBezier(p1: DecoPoint, p2: DecoPoint, p3: DecoPoint, p4: DecoPoint, mint?: number, maxt?: number): void;
  /** An arc from the origin, centre (radius, 0), as RenderAPI.Arc. */
  addArc(radius: number, angle: number): void;
  /** A circle: radius 1 at the origin, of `radius` at the origin, or at a point / in a frame. */
  addCircle(): void;
  addCircle(radius: number): void;
  addCircle(at: DecoPoint | Frame2 | Frame3, radius: number): void;
  /** A polygon of the points (the first `count` of them when given). */
  addPolygon(points: Array<DecoPoint | Frame2 | Frame3>, count?: number): void;
  /** A point at the origin, or at `v`. */
  addPoint(v?: DecoPoint | Frame2 | Frame3): void;
  /** Colours the whole geometry — the primitives already in it and those added later — with the stroke or fill colour (kind), or both (vector without a kind); the last setColor of a kind wins; components 0…1. */
  setColor(kind: DecoConstant, r: number, g: number, b: number, a?: number): void;
  setColor(kind: DecoConstant, rgb: DecoPoint, a?: number): void;
  setColor(rgb: DecoPoint, a?: number): void;
  /** The frame of the primitives added after this call. */
  setFrame(frame: Frame2 | Frame3): void;
  /** Multiplies the frame of later primitives by `frame` (on the right). */
  multFrame(frame: Frame2 | Frame3): void;
  /** Saves the frame of later primitives. */
  pushFrame(): void;
  /** Restores the frame saved by pushFrame. */
  popFrame(): void;
  /** Transforms everything added so far by `frame`. */
  applyFrame(frame: Frame2 | Frame3): void;
  /** Sends the primitives to `api`; with a truthy flag (kRenderGeometryBBox) only the bounding box, as a polygon. */
  render(api: DecoRenderAPI, flag?: number | boolean): void;
  /** Makes the primitives an instance of `api` (drawing it); render(api) then draws the instance. */
  instantiate(api: DecoRenderAPI): void;
  /** kGetBoundingBox: [min, max] (null when empty). */
  getValue(what: DecoConstant): any;
  /** kGetGeometryLength: the length; kGetPointAlongGeometry / kGetNormalAlongGeometry, distance: a Vector2 (null when empty). */
  getValue(what: DecoConstant, distance: number): any;
}
/** Another name for Geometry. */
declare const DecoGeometry: typeof Geometry;

/** Math.random draws from the engine's generator (seeded by `deco run --seed`); Math.random(seed) reseeds it first. */
interface Math {
  /** The next number in [0, 1) of the engine's generator; with a seed, reseeds it first. */
  random(seed?: number): number;
}

// ---------------------------------------------------------------------------------------------
// Symmetry (paper Section 5.2, docs/scriptal-api.md "Symmetry"; src/engine/symmetry.h has the
// conventions).

/** Symmetry type (600): no symmetry: the identity alone. */
declare const kSymmetryNone: number;
/** Symmetry type (601): (frame, local): the mirror x → -x across the frame's heading axis. */
declare const kSymmetryLineReflection: number;
/** Symmetry type (602): (frame, local): the half turn about the frame's origin. */
declare const kSymmetryPointReflection: number;
/** Symmetry type (603): (n, frame): n rotations by 360°/n about the frame's origin. */
declare const kSymmetryRotation: number;
/** Symmetry type (604): (n, frame): the n rotations, then the n mirrors between them (2n copies). */
declare const kSymmetryDihedral: number;
/** Symmetry type (605): (n, distance, frame, local): n copies, k·distance along the frame's right axis. */
declare const kSymmetryTranslation: number;
/** Symmetry type (606): (n, distance, frame, local): as kSymmetryTranslation, every odd copy mirrored y → -y. */
declare const kSymmetryGlideReflection: number;
/** Symmetry type (607): (n, scale0, ratio, frame, local): copies scaled by scale0·ratio^k about the frame's origin. */
declare const kSymmetryDilatation: number;
/** Symmetry type (608): (n, angle0, angleStep, scale0, ratio, frame, local): turned by angle0 + k·angleStep (rotateDeg's sign: clockwise with y up) and scaled by scale0·ratio^k. */
declare const kSymmetryDilativeRotation: number;
/** Symmetry type (609): ([n,] angle0, angleStep, scale0, ratio, frame, local): as kSymmetryDilativeRotation while the copies can be seen in the window (at most n). */
declare const kSymmetryInfiniteDilativeRotation: number;
/** Symmetry type (610): frieze p1 (hop) (step, frame, local): translations by step along x, clipped to the window. */
declare const kSymmetryFriezeTranslation: number;
/** Symmetry type (611): frieze p11m (jump) (step, frame, local): plus the mirror in the frieze's axis, y → -y. */
declare const kSymmetryFriezeTranslationLineReflection: number;
/** Symmetry type (612): frieze p1m1 (sidle) (step, frame, local): plus mirrors across the frieze, x → -x. */
declare const kSymmetryFriezeTranslationMirrorReflection: number;
/** Symmetry type (613): frieze p2 (spinning hop) (step, frame, local): plus half turns. */
declare const kSymmetryFriezeTranslationPointReflection: number;
/** Symmetry type (614): frieze p2mm (spinning jump) (step, frame, local): both mirrors. */
declare const kSymmetryFriezeTranslationDoubleReflection: number;
/** Symmetry type (615): frieze p11g (step) (step, frame, local): a glide by step/2. */
declare const kSymmetryFriezeGlideReflection: number;
/** Symmetry type (616): frieze p2mg (spinning sidle) (step, frame, local): mirrors across, glides and half turns. */
declare const kSymmetryFriezeGlideReflectionRotation: number;
/** Symmetry type (620): wallpaper group p1 (uStep[, vStep], frame, local), any lattice (skew the frame for an oblique one) lattice; clipped to the window. */
declare const kSymmetryWallpaperP1: number;
/** Symmetry type (621): wallpaper group p2 (uStep[, vStep], frame, local), any lattice (skew the frame for an oblique one) lattice; clipped to the window. */
declare const kSymmetryWallpaperP2: number;
/** Symmetry type (622): wallpaper group pm (uStep[, vStep], frame, local), rectangular lattice; clipped to the window. */
declare const kSymmetryWallpaperPM: number;
/** Symmetry type (623): wallpaper group pg (uStep[, vStep], frame, local), rectangular lattice; clipped to the window. */
declare const kSymmetryWallpaperPG: number;
/** Symmetry type (624): wallpaper group cm (uStep[, vStep], frame, local), rhombic (a centred uStep × vStep rectangle) lattice; clipped to the window. */
declare const kSymmetryWallpaperCM: number;
/** Symmetry type (625): wallpaper group pmm (uStep[, vStep], frame, local), rectangular lattice; clipped to the window. */
declare const kSymmetryWallpaperPMM: number;
/** Symmetry type (626): wallpaper group pmg (uStep[, vStep], frame, local), rectangular lattice; clipped to the window. */
declare const kSymmetryWallpaperPMG: number;
/** Symmetry type (627): wallpaper group pgg (uStep[, vStep], frame, local), rectangular lattice; clipped to the window. */
declare const kSymmetryWallpaperPGG: number;
/** Symmetry type (628): wallpaper group cmm (uStep[, vStep], frame, local), rhombic (a centred uStep × vStep rectangle) lattice; clipped to the window. */
declare const kSymmetryWallpaperCMM: number;
/** Symmetry type (629): wallpaper group p4 (uStep[, vStep], frame, local), square: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP4: number;
/** Symmetry type (630): wallpaper group p4m (uStep[, vStep], frame, local), square: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP4M: number;
/** Symmetry type (631): wallpaper group p4g (uStep[, vStep], frame, local), square: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP4G: number;
/** Symmetry type (632): wallpaper group p3 (uStep[, vStep], frame, local), hexagonal: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP3: number;
/** Symmetry type (633): wallpaper group p3m1 (uStep[, vStep], frame, local), hexagonal: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP3M1: number;
/** Symmetry type (634): wallpaper group p31m (uStep[, vStep], frame, local), hexagonal: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP31M: number;
/** Symmetry type (635): wallpaper group p6 (uStep[, vStep], frame, local), hexagonal: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP6: number;
/** Symmetry type (636): wallpaper group p6m (uStep[, vStep], frame, local), hexagonal: vStep = uStep lattice; clipped to the window. */
declare const kSymmetryWallpaperP6M: number;
/** (650) `local` of Symmetry.set: the members' drawing is the motif in the frame's local coordinates; every copy moves with the frame (M = F·G). */
declare const kTransformToLocal: number;
/** (651) `local` of Symmetry.set: the group placed at the frame, with the first copy the drawing itself (M = F·G·G0⁻¹·F⁻¹). */
declare const kFirstMatrixIsIdentity: number;
/** The golden angle 180°·(3 − √5) = 137.507764…°, an angleStep for kSymmetryDilativeRotation. */
declare const kFibonacciAngleInDegrees: number;

/**
 * A symmetry module: add it with Engine.addModule before its members, then symmetry.addModule(m).
 * Its members are rendered once and drawn under each of its matrices (in SVG, one <use> each);
 * modules they add join it. Without `frame` the group is placed at the origin; `local` is "",
 * kTransformToLocal or kFirstMatrixIsIdentity (default "": M = F·G·F⁻¹, the group placed at the
 * frame acting on the drawing where it is). Tilings need Engine.setSceneBBox.
 */
interface Symmetry {
  /** Chooses the group: a kSymmetry… type and its parameters (see each constant), then optionally a frame and `local`. Bad parameters throw, naming the type. Returns this. */
  set(type: DecoConstant, ...parameters: Array<number | DecoFrame<any> | string>): Symmetry;
  /** The same as set (the paper's name). */
  setSymmetry(type: DecoConstant, ...parameters: Array<number | DecoFrame<any> | string>): Symmetry;
  /** Makes a module, or another symmetry (nesting: outer × inner), a member. Returns the member. */
  addModule<T extends object>(moduleOrSymmetry: T): T;
}
interface SymmetryConstructor {
  new (): Symmetry;
  /** Symmetry() without new also makes one. */
  (): Symmetry;
}
declare const Symmetry: SymmetryConstructor;

/**
 * The Topology of symmetry membership: a member is connected to its symmetry under kSymmetryLabel
 * and back. Connecting either way (or symmetry.addModule) adds both; removing either removes both.
 */
declare const SymmetryTopology: DecoTopology;

// ---------------------------------------------------------------------------------------------
// Global functions the engine calls by name, if the scriptal defines them
// (docs/scriptal-api.md "Global functions the engine calls by name").

/** Optional: called before each simulation step. */
declare var StartEach: (() => void) | undefined;
/** Optional: called before each render pass, before the modules render. */
declare var StartEachRender: ((api: DecoRenderAPI) => void) | undefined;
/** Optional: called after each render pass, after the modules rendered. */
declare var EndEachRender: ((api: DecoRenderAPI) => void) | undefined;
/** Optional: called after `deco run --set NAME=VALUE` has set the global NAME (one no menu declares). */
declare var variableUpdated: ((name: string) => void) | undefined;
/** Optional: called when the tool is switched off (the host loads another scriptal); return 1 to ask for a redraw. */
declare var Deactivate: (() => number | void) | undefined;
/** Optional: the scriptal's own state, stored by the host with each undo step (return a fresh value: it is kept as it is). */
declare var GetUndoData: (() => any) | undefined;
/** Optional: given back the GetUndoData value of the undo step being undone (its start) or redone (its end). */
declare var SetUndoData: ((data: any) => void) | undefined;

// ---------------------------------------------------------------------------------------------
// Menus (paper Section 8.1, docs/scriptal-api.md "Menus"; src/script/js/menu.js,
// src/engine/menu.h).

/**
 * A Flash-style menu item: `[varName, initial, label, range?, precisionOrUnit?, unit?]`. The
 * name's first letter gives the type: `i` integer (range [0, 1]: a checkbox, held as 1/0), `f`
 * float, `v` colour (a Vector3/Vector4 or an array of 3 or 4 numbers, range [0, 1]), `s`
 * string, `b` boolean (a checkbox held as true/false). A range that is an array of labels
 * makes a drop-down (i or f) whose value is 1-based. `precisionOrUnit`: digits after the point
 * (a number) or the unit (a string). `["sdiv", "divider", " ", [0, 0]]` is a separator.
 * Labels, titles and units `"$$$/Key=Text"` show their Text.
 */
type DecoMenuItem = [varName: string, initial: any, label?: string, range?: [number, number] | string[],
                     precisionOrUnit?: number | string, unit?: string];
/** A Flash-style menu: its title, then its items. */
type DecoMenu = [title: string, ...items: DecoMenuItem[]];

/** `"$$$/Key=Text"` → `"Text"`, with `%1`, `%2` … replaced by the arguments; other text unchanged. */
declare function localize(text: string, ...args: any[]): string;

/** A Photoshop-CC-style menu item, bound to `modelParameters[varName]`. */
interface DecoPhotoshopMenuItem {
  itemName?: string;
  itemUnit?: string;
  /**
   * slider — a number in [itemMin, itemMax] in steps of itemStep; checkbox — true/false (or 1/0);
   * dropdownlist — the 0-based index of an entry of itemList (the host's menu numbers them from
   * 1); edittext — a number (bounded when itemMin < itemMax) or a string; colorpicker — [r, g, b]
   * in [0, 1].
   */
  itemType: "slider" | "checkbox" | "dropdownlist" | "edittext" | "colorpicker";
  /** The default; the bound field's own value is used when it has one. */
  itemValue?: any;
  itemMin?: number;
  itemMax?: number;
  itemStep?: number;
  itemList?: (string | { item: string; image?: string })[];
  varName: string;
  /** Photoshop's dialog details (greyed items, images, widths): accepted, not modelled. */
  disableItems?: any[];
  [detail: string]: any;
}
interface DecoPhotoshopMenuPanel {
  /** The panel's title; empty: the menu's title. */
  panelName?: string;
  panelMenu: DecoPhotoshopMenuItem[];
  [detail: string]: any;
}
/**
 * Photoshop CC style: the dialog of a scripted pattern, read by `Engine.evalFile("_Deco Menu.jsx")`.
 * The script defines `modelParameters`, `run(api, parameters, scale)` (drawing with `api` and
 * `parameters` only) and this object, includes the menu, then calls
 * `run(RenderAPI, modelParameters, 1)` itself unless `skipRun`.
 */
declare var decoMenu: { menuTitle?: string; panels: DecoPhotoshopMenuPanel[]; [detail: string]: any } | undefined;
/** The parameters decoMenu's items are bound to (the script defines it). */
declare var modelParameters: { [name: string]: any } | undefined;
/** Set by the menu include: a copy of modelParameters; `parameters == previewParameters` tells a preview run (never, in OpenDeco). deco fill sets it to null before the script runs. */
declare var previewParameters: { [name: string]: any } | null | undefined;
/** Set by the menu include to false (and by deco fill before the script runs); a host that interrupts a run sets it, and `run` returns early (OpenDeco never does). */
declare var restart: boolean | undefined;
/** Set by the menu include to false unless the host set it: true means "do not run the model". */
declare var skipRun: boolean | undefined;
/** Photoshop's live-preview switch, set by scripts; not used. */
declare var livePreview: number | undefined;

// ---------------------------------------------------------------------------------------------
// ModelAPI (docs/scriptal-api.md "ModelAPI"; src/script/js/model_api.js, include/deco/model.h):
// Photoshop CC's native models, grown in C++ from a panel's values.

/** A model parameter's value: a number, a boolean, a string, or a colour (components in 0…1 or 0…255). */
type DecoModelValue = number | boolean | string | Vector3 | Vector4 | number[] | { r: number; g: number; b: number; a?: number };
interface DecoModelAPI {
  /** Chooses the model called `name` ("Tree", "Flame", or a libdeco-model-<Name>.so from a trusted folder): true when there is one; false leaves none chosen. */
  chooseModel(name: string): boolean;
  /**
   * Grows the chosen model from `parameters` (the panel's values) in the pattern fill's area, from the selected
   * paths or the bottom centre, and draws it into `api`. `scale` (default 1) multiplies its sizes; `isPreview`
   * draws coarser with the same layout. Throws naming the model and the parameter for a value it refuses, and
   * when no model is chosen or the run is not a pattern fill.
   */
  run(api: DecoRenderAPI, parameters: { [name: string]: DecoModelValue | undefined }, scale?: number, isPreview?: boolean): void;
}
declare const ModelAPI: DecoModelAPI;

// ---------------------------------------------------------------------------------------------
// MeshLoader (paper Section 9.1.2, Appendix H; src/script/js/mesh_loader.js): a user object,
// made a global by Engine.loadUserObject("MeshLoader").

interface DecoMeshLoaderOptions {
  /** Interior edges whose faces' normals differ by more than this many degrees are creases (default 60; 180: only edges between different OBJ smoothing groups). */
  creaseAngle?: number;
}
interface DecoMeshLoader {
  /**
   * Loads an OBJ file (relative to the scriptal), triangulated, as one module `new <constructorName>(position: Vector3)`
   * per vertex on a face (in file order), added to `engine`, and connects them in `topology`:
   * "vertex" — the ring of neighbours, counter-clockwise seen from outside (for a face (v, a, b), b follows a);
   * a boundary vertex's ring is an open fan from one boundary neighbour to the other;
   * "boundary" — a boundary vertex's two boundary neighbours, [first, last] of its ring;
   * "crease" — the neighbours across crease edges, in ring order.
   * Returns the modules. Throws for a missing file, a parse error or degenerate face (file:line), a non-manifold vertex or edge (its OBJ vertex numbers).
   */
  load(file: string, constructorName: string | (new (position: Vector3) => object), engine: DecoEngine,
       topology: DecoTopology, options?: DecoMeshLoaderOptions): object[];
}
/** Defined by Engine.loadUserObject("MeshLoader"). */
declare var MeshLoader: DecoMeshLoader;
