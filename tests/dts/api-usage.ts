// Type-checks deco.d.ts against code that uses the scriptal API the way scriptals do (ctest
// dts.compile): a declaration that is missing or wrong fails the test. Never run.

const info = {} as DecoBrushMouseInfo;
const at: Vector3 = info.mousepos;
const pressed: boolean = info.buttondown === 1 && info.pressure > 50;

const leaf = new Image("leaf.png");
const size: Vector2 = leaf.getSize();
leaf.setParameter(kpsColorBlendMode, kpsBlendMultiply);
RenderAPI.pushMatrix();
RenderAPI.translate(size.x / 2, size.y / 2);
RenderAPI.Color(kFillColor, 0.8, 0.4, 0.2);
leaf.render(RenderAPI);
RenderAPI.popMatrix();

Engine.setParameter(kSceneYDown, 1);
Engine.setParameter(kRunSimulation, 1);
Engine.makeMenu("Initial", ["Brush", ["fLength", 0.5, "Stem length:", [0.1, 2], 2, "cm"], ["sdiv", "divider", " ", [0, 0]]]);
Engine.setInitialObject({ produce(engine: DecoEngine) { engine.setParameter(kRunSimulation, 1); } });
Engine.exposeGeometry("Shape to fill", "fillShape");
RenderAPI.command(kCommandNewGroup);
RenderAPI.setParameter(kDecoHandleFlag, 1);

const stroke = Engine.addEnvironment("Stroke") as DecoEnvironment & DecoStrokeMethods;
const art = new Geometry();
art.addPolygon([new Vector2(0, -1), new Vector2(4, -1), new Vector2(4, 1), new Vector2(0, 1)]);
art.setColor(new Vector3(0.2, 0.5, 0.2));                 // the whole art: stroke and fill
RenderAPI.Color(0.3, 0.6, 0.2, 0.5);                        // no kind: stroke and fill, with alpha
stroke.setPath([new Vector2(0, 0), new Vector3(50, 20, 0), new Vector2(100, 0)], 0.5);
stroke.setArt(art);
stroke.setWidth([new Vector2(0, 2), new Vector2(0.5, 12), new Vector2(1, 2)]);
stroke.setWidth(8);
stroke.render(RenderAPI);
const strokeLength: number = stroke.query().length;
const firstCubic: Vector2[] = stroke.query().segments[0];

const grid = Engine.addEnvironment("PointGrid") as DecoPointGrid;
grid.initialize(1, 512, 512);
const spot = new Frame2().scale(2, 0.5).translate(1, 1);
const taken: boolean = grid.collides(spot.position(), kPointGridAddWhenNoCollision) && grid.query().points > 0;
const collision = Engine.addEnvironment("Collision") as DecoEnvironment & DecoCollisionMethods;
const collided: boolean = collision.query() === 1 && collision.query("stored").shapes > 0;
const stageScale: Vector3 = RenderAPI.getParameter("BBoxScale");
const stage: Vector3[] = RenderAPI.getParameter(kUpdatedBoundingBox);

const treeParameters = { mTreeType: 19, lightDirection: 90, flatLeaves: true, leavesColor: [0.3, 0.5, 0.2], stemColor: new Vector3(0.4, 0.3, 0.2) };
const chosen: boolean = ModelAPI.chooseModel("Tree");
if (chosen) ModelAPI.run(RenderAPI, treeParameters, 1, false);
ModelAPI.run(RenderAPI, { leafColor: { r: 0.9, g: 0.7, b: 0.8 } });

export { at, pressed, taken, collided, stageScale, stage, chosen };
const contour = new Curve();
const f1 = new Frame2d(), f2 = new Frame2d();
f1.setPosition(-0.5, 0);
f2.setPosition(0.5, 0);
contour.addBezier(f1, f2).addLine(new Vector2(-0.5, 0)).setNumSegments(0, 8).setNumSegments(1, 1);
const profile = new Curve().addLine(new Vector2(1, 0), new Vector2(0.5, 1)).addArc(-0.2, -90).addCircle(2);
profile.setNumSegments(12);
const base = new GenCylPoint(new Frame3()).setContour(contour).addProfile(profile, 0.5);
const tip = new GenCylPoint();
tip.setFrame(new Frame3().translate(0, 2, 0));
const segments: number = contour.primitiveCount() + base.profiles.length;
RenderAPI.genCylinder(base, tip);
const sun = new Light().setDirection(0, -1, 0).setDiffuse([1, 1, 0.9]).setAmbient(new Vector3(0.1, 0.1, 0.1));
new Light().setPosition(new Vector3(0, 5, 0)).setAttenuation(1, 0.1, 0.01).setSpecular([1, 1, 1]);
RenderAPI.setLight(0, sun);
RenderAPI.setMaterial(kFrontAndBack, new Material().setDiffuse([1, 0, 0, 0.5]).setSpecular([1, 1, 1]).setShininess(40).setEmission([0, 0, 0]));
RenderAPI.setMaterial(kBack, null);
