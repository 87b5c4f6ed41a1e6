// The named constants of the scriptal API (paper Appendices A and D, docs/scriptal-api.md): one
// table, from which the script layer installs the JS globals and by which string spellings such as
// "save render calls" or "apply frame" are resolved (docs/scriptal-api.md "Names and spellings").
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace deco {

namespace k {
// Return codes of produce / render / environment<Name>; undefined means kCallAgain.
inline constexpr int DontCallAgain = 0;
inline constexpr int CallAgain = 1;

// Colour kinds (also the operand of the Color command in a CommandList).
inline constexpr int StrokeColor = 0;
inline constexpr int FillColor = 1;

// Engine.setParameter / getParameter.
inline constexpr int ApplyFrame = 101;
inline constexpr int InsertModule = 102;
inline constexpr int RandomEnvironment = 103;
inline constexpr int IncrementalRender = 104;
inline constexpr int RunSimulation = 105;
inline constexpr int NumSimulationSteps = 106;
inline constexpr int Cancelled = 107;
// Engine.setParameter(kUpdateTopology, topology, parentLabel, childLabel) (handled in JS).
inline constexpr int UpdateTopology = 108;
// The scene's y direction as the scriptal declares it: 1 down (a document: Flash stage, Photoshop),
// 0 up (the paper's figures). Hosts use it unless told otherwise (deco run --y-down / --y-up).
inline constexpr int SceneYDown = 109;
// Values of InsertModule.
inline constexpr int InsertAtEnd = 120;
inline constexpr int KeepInPlace = 121;

// Engine.setModuleParameter / getModuleParameter.
inline constexpr int Call = 201;
inline constexpr int ModuleProcessed = 202;
inline constexpr int ModuleApplyFrame = 203;
inline constexpr int ModuleSaveRenderCalls = 204;
inline constexpr int ModuleDontUndo = 205;
inline constexpr int Produce = 210;
inline constexpr int Render = 211;

// Topology.setParameter / getParameter, and the label of SymmetryTopology's connections.
inline constexpr int DelayedUpdates = 501;
inline constexpr int SymmetryLabel = 502;

// RenderAPI.setParameter / getParameter.
inline constexpr int ModuleID = 301;
inline constexpr int GeometryID = 302;
inline constexpr int RenderID = 303;
inline constexpr int RenderOrder = 304;
inline constexpr int RenderOnTop = 305;
inline constexpr int RenderOnBottom = 306;
// As values of kRenderOrder they need a group id: RenderAPI.setParameter(kRenderOrder,
// kRenderBelow, id) is recorded as setParameter(kRenderBelow, id) (and kRenderAbove alike).
inline constexpr int RenderBelow = 307;
inline constexpr int RenderAbove = 308;
inline constexpr int UseSingleShape = 309;
inline constexpr int MergePolygons = 310;
inline constexpr int PickAllGeometry = 311;
inline constexpr int DecoHandleFlag = 312;
inline constexpr int DecoInactiveHandle = 313;
inline constexpr int RenderAPIname = 314;
inline constexpr int UpdatedBoundingBox = 315;
inline constexpr int DeleteGroupShape = 316;
inline constexpr int BBoxScale = 317;

// RenderAPI.command.
inline constexpr int CommandNewGroup = 401;
inline constexpr int CommandNextFrame = 402;
inline constexpr int EmptyFrame = 403;
inline constexpr int psStartTask = 404;
inline constexpr int psFinishTask = 405;

// Geometry (paper Appendix E): render's bounding-shape flag (1, so that the `1` a module's
// render receives from an environment may be passed on as it is) and getValue's queries.
inline constexpr int RenderGeometryBBox = 1;
inline constexpr int GetBoundingBox = 901;
inline constexpr int GetGeometryLength = 902;
inline constexpr int GetPointAlongGeometry = 903;
inline constexpr int GetNormalAlongGeometry = 904;

// RenderAPI.setMaterial's faces (render/lighting.h MaterialFace).
inline constexpr int Front = 951;
inline constexpr int Back = 952;
inline constexpr int FrontAndBack = 953;

// Engine.addEnvironment's flag: the environment gets no input events.
inline constexpr int EnvDontProcessEvents = 800;

// The Collision environment (env/collision_environment.h).
inline constexpr int DontAddGeometry = 701;
inline constexpr int DontRenderGeometry = 702;
inline constexpr int GrowGrid = 703;
inline constexpr int BoundaryOutside = 704;

// The Brush environment's query (env/brush_environment.h).
inline constexpr int BrushGetMouseInfo = 850;

// The PointGrid environment's collides flag (env/point_grid_environment.h).
inline constexpr int PointGridAddWhenNoCollision = 860;

// The BiggestCircle environment's queries (paper Section 9.1.3, Listing 3).
inline constexpr int BigCircleSetCreateMethod = 751;
inline constexpr int BigCircleFindCircle = 752;
inline constexpr int BigCircleGetCircle = 753;
inline constexpr int BigCircleSetMinRadius = 754;
inline constexpr int BigCircleSetBoundary = 755;
// Symmetry.set / setSymmetry types (paper Section 5.2, docs/scriptal-api.md "Symmetry"; see
// engine/symmetry.h) and the `local` placements.
inline constexpr int SymmetryNone = 600;
inline constexpr int SymmetryLineReflection = 601;
inline constexpr int SymmetryPointReflection = 602;
inline constexpr int SymmetryRotation = 603;
inline constexpr int SymmetryDihedral = 604;
inline constexpr int SymmetryTranslation = 605;
inline constexpr int SymmetryGlideReflection = 606;
inline constexpr int SymmetryDilatation = 607;
inline constexpr int SymmetryDilativeRotation = 608;
inline constexpr int SymmetryInfiniteDilativeRotation = 609;
inline constexpr int SymmetryFriezeTranslation = 610;
inline constexpr int SymmetryFriezeTranslationLineReflection = 611;
inline constexpr int SymmetryFriezeTranslationMirrorReflection = 612;
inline constexpr int SymmetryFriezeTranslationPointReflection = 613;
inline constexpr int SymmetryFriezeTranslationDoubleReflection = 614;
inline constexpr int SymmetryFriezeGlideReflection = 615;
inline constexpr int SymmetryFriezeGlideReflectionRotation = 616;
inline constexpr int SymmetryWallpaperP1 = 620;
inline constexpr int SymmetryWallpaperP2 = 621;
inline constexpr int SymmetryWallpaperPM = 622;
inline constexpr int SymmetryWallpaperPG = 623;
inline constexpr int SymmetryWallpaperCM = 624;
inline constexpr int SymmetryWallpaperPMM = 625;
inline constexpr int SymmetryWallpaperPMG = 626;
inline constexpr int SymmetryWallpaperPGG = 627;
inline constexpr int SymmetryWallpaperCMM = 628;
inline constexpr int SymmetryWallpaperP4 = 629;
inline constexpr int SymmetryWallpaperP4M = 630;
inline constexpr int SymmetryWallpaperP4G = 631;
inline constexpr int SymmetryWallpaperP3 = 632;
inline constexpr int SymmetryWallpaperP3M1 = 633;
inline constexpr int SymmetryWallpaperP31M = 634;
inline constexpr int SymmetryWallpaperP6 = 635;
inline constexpr int SymmetryWallpaperP6M = 636;
inline constexpr int TransformToLocal = 650;
inline constexpr int FirstMatrixIsIdentity = 651;
// Photoshop pattern-fill mode (docs/scriptal-api.md): RenderAPI.getParameter keys of the fill
// (1001–1009), the Image / pattern blend parameters and the kpsBlend<Mode> values, which the render
// layer reads (render/image_blending.h, whose static_asserts keep the two in step).
inline constexpr int psSize = 1001;
inline constexpr int psOrigin = 1002;
inline constexpr int psPattern = 1003;
inline constexpr int psSelectedPaths = 1004;
inline constexpr int psVisibleSize = 1005;
inline constexpr int psVisibleOrigin = 1006;
inline constexpr int psForegroundColor = 1007;
inline constexpr int psPixelCoverage = 1008;
inline constexpr int psUseOpenGL = 1009;
inline constexpr int psColorBlendMode = 1010;
inline constexpr int psPatternBlendMode = 1011;
inline constexpr int psBlendNormal = 1050;
inline constexpr int psBlendDarken = 1051;
inline constexpr int psBlendLighten = 1052;
inline constexpr int psBlendHue = 1053;
inline constexpr int psBlendSaturation = 1054;
inline constexpr int psBlendColor = 1055;
inline constexpr int psBlendLuminosity = 1056;
inline constexpr int psBlendMultiply = 1057;
inline constexpr int psBlendScreen = 1058;
inline constexpr int psBlendDissolve = 1059;
inline constexpr int psBlendOverlay = 1060;
inline constexpr int psBlendHardLight = 1061;
inline constexpr int psBlendSoftLight = 1062;
inline constexpr int psBlendDifference = 1063;
inline constexpr int psBlendExclusion = 1064;
inline constexpr int psBlendColorDodge = 1065;
inline constexpr int psBlendColorBurn = 1066;
inline constexpr int psBlendLinearDodge = 1067;
inline constexpr int psBlendLinearBurn = 1068;
inline constexpr int psBlendLinearLight = 1069;
inline constexpr int psBlendVividLight = 1070;
inline constexpr int psBlendPinLight = 1071;
inline constexpr int psBlendHardMix = 1072;
inline constexpr int psBlendLighterColor = 1073;
inline constexpr int psBlendDarkerColor = 1074;
inline constexpr int psBlendSubtraction = 1075;
inline constexpr int psBlendDivide = 1076;
// The golden angle 180° (3 - √5), a non-integer constant: not in namedConstants(); the prelude
// (symmetry.js) defines the JS global with the same value.
inline constexpr double FibonacciAngleInDegrees = 137.50776405003785;
}  // namespace k

struct NamedConstant {
  std::string_view name;  // as the scriptal spells it, e.g. "kApplyFrame"
  int value;
};

std::span<const NamedConstant> namedConstants();

// Resolves a constant given by name: "kApplyFrame", "apply frame", "ApplyFrame", "save render
// calls" (= kModuleSaveRenderCalls) and "DeleteGroupShape" all work; case and spaces are
// ignored, and the prefixes "k" and "kModule" are optional.
std::optional<int> constantFromName(std::string_view spelling);

}  // namespace deco
