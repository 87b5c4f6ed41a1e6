#include "core/constants.h"

#include <array>
#include <cctype>
#include <string>

namespace deco {
namespace {

#define DECO_CONSTANT(name) NamedConstant{"k" #name, k::name}
constexpr std::array kConstants{
    DECO_CONSTANT(DontCallAgain),      DECO_CONSTANT(CallAgain),
    DECO_CONSTANT(StrokeColor),        DECO_CONSTANT(FillColor),
    DECO_CONSTANT(ApplyFrame),         DECO_CONSTANT(InsertModule),
    DECO_CONSTANT(RandomEnvironment),  DECO_CONSTANT(IncrementalRender),
    DECO_CONSTANT(RunSimulation),      DECO_CONSTANT(NumSimulationSteps),
    DECO_CONSTANT(Cancelled),          DECO_CONSTANT(InsertAtEnd),
    DECO_CONSTANT(KeepInPlace),        DECO_CONSTANT(Call),
    DECO_CONSTANT(ModuleProcessed),    DECO_CONSTANT(ModuleApplyFrame),
    DECO_CONSTANT(ModuleSaveRenderCalls), DECO_CONSTANT(ModuleDontUndo),
    DECO_CONSTANT(Produce),            DECO_CONSTANT(Render),
    DECO_CONSTANT(ModuleID),           DECO_CONSTANT(GeometryID),
    DECO_CONSTANT(RenderID),           DECO_CONSTANT(RenderOrder),
    DECO_CONSTANT(RenderOnTop),        DECO_CONSTANT(RenderOnBottom),
    DECO_CONSTANT(RenderBelow),        DECO_CONSTANT(RenderAbove),
    DECO_CONSTANT(UseSingleShape),     DECO_CONSTANT(MergePolygons),
    DECO_CONSTANT(PickAllGeometry),    DECO_CONSTANT(DecoHandleFlag),
    DECO_CONSTANT(DecoInactiveHandle), DECO_CONSTANT(RenderAPIname),
    DECO_CONSTANT(UpdatedBoundingBox), DECO_CONSTANT(DeleteGroupShape),
    DECO_CONSTANT(BBoxScale),          DECO_CONSTANT(CommandNewGroup),
    DECO_CONSTANT(CommandNextFrame),   DECO_CONSTANT(EmptyFrame),
    DECO_CONSTANT(psStartTask),        DECO_CONSTANT(psFinishTask),
    DECO_CONSTANT(UpdateTopology),     DECO_CONSTANT(SceneYDown),     DECO_CONSTANT(DelayedUpdates),
    DECO_CONSTANT(SymmetryLabel),
    DECO_CONSTANT(RenderGeometryBBox), DECO_CONSTANT(GetBoundingBox),
    DECO_CONSTANT(GetGeometryLength),  DECO_CONSTANT(GetPointAlongGeometry),
    DECO_CONSTANT(GetNormalAlongGeometry), DECO_CONSTANT(EnvDontProcessEvents),
    DECO_CONSTANT(Front),              DECO_CONSTANT(Back),           DECO_CONSTANT(FrontAndBack),
    DECO_CONSTANT(DontAddGeometry),    DECO_CONSTANT(DontRenderGeometry),
    DECO_CONSTANT(GrowGrid),           DECO_CONSTANT(BoundaryOutside),
    DECO_CONSTANT(BigCircleSetCreateMethod), DECO_CONSTANT(BigCircleFindCircle),
    DECO_CONSTANT(BigCircleGetCircle), DECO_CONSTANT(BigCircleSetMinRadius),
    DECO_CONSTANT(BigCircleSetBoundary), DECO_CONSTANT(BrushGetMouseInfo),
    DECO_CONSTANT(PointGridAddWhenNoCollision),
    DECO_CONSTANT(SymmetryNone),
    DECO_CONSTANT(SymmetryLineReflection),
    DECO_CONSTANT(SymmetryPointReflection),
    DECO_CONSTANT(SymmetryRotation),
    DECO_CONSTANT(SymmetryDihedral),
    DECO_CONSTANT(SymmetryTranslation),
    DECO_CONSTANT(SymmetryGlideReflection),
    DECO_CONSTANT(SymmetryDilatation),
    DECO_CONSTANT(SymmetryDilativeRotation),
    DECO_CONSTANT(SymmetryInfiniteDilativeRotation),
    DECO_CONSTANT(SymmetryFriezeTranslation),
    DECO_CONSTANT(SymmetryFriezeTranslationLineReflection),
    DECO_CONSTANT(SymmetryFriezeTranslationMirrorReflection),
    DECO_CONSTANT(SymmetryFriezeTranslationPointReflection),
    DECO_CONSTANT(SymmetryFriezeTranslationDoubleReflection),
    DECO_CONSTANT(SymmetryFriezeGlideReflection),
    DECO_CONSTANT(SymmetryFriezeGlideReflectionRotation),
    DECO_CONSTANT(SymmetryWallpaperP1),
    DECO_CONSTANT(SymmetryWallpaperP2),
    DECO_CONSTANT(SymmetryWallpaperPM),
    DECO_CONSTANT(SymmetryWallpaperPG),
    DECO_CONSTANT(SymmetryWallpaperCM),
    DECO_CONSTANT(SymmetryWallpaperPMM),
    DECO_CONSTANT(SymmetryWallpaperPMG),
    DECO_CONSTANT(SymmetryWallpaperPGG),
    DECO_CONSTANT(SymmetryWallpaperCMM),
    DECO_CONSTANT(SymmetryWallpaperP4),
    DECO_CONSTANT(SymmetryWallpaperP4M),
    DECO_CONSTANT(SymmetryWallpaperP4G),
    DECO_CONSTANT(SymmetryWallpaperP3),
    DECO_CONSTANT(SymmetryWallpaperP3M1),
    DECO_CONSTANT(SymmetryWallpaperP31M),
    DECO_CONSTANT(SymmetryWallpaperP6),
    DECO_CONSTANT(SymmetryWallpaperP6M),
    DECO_CONSTANT(TransformToLocal),
    DECO_CONSTANT(FirstMatrixIsIdentity),
    DECO_CONSTANT(psSize),             DECO_CONSTANT(psOrigin),
    DECO_CONSTANT(psPattern),          DECO_CONSTANT(psSelectedPaths),
    DECO_CONSTANT(psVisibleSize),      DECO_CONSTANT(psVisibleOrigin),
    DECO_CONSTANT(psForegroundColor),  DECO_CONSTANT(psPixelCoverage),
    DECO_CONSTANT(psUseOpenGL),        DECO_CONSTANT(psColorBlendMode),
    DECO_CONSTANT(psPatternBlendMode),
    DECO_CONSTANT(psBlendNormal),
    DECO_CONSTANT(psBlendDarken),
    DECO_CONSTANT(psBlendLighten),
    DECO_CONSTANT(psBlendHue),
    DECO_CONSTANT(psBlendSaturation),
    DECO_CONSTANT(psBlendColor),
    DECO_CONSTANT(psBlendLuminosity),
    DECO_CONSTANT(psBlendMultiply),
    DECO_CONSTANT(psBlendScreen),
    DECO_CONSTANT(psBlendDissolve),
    DECO_CONSTANT(psBlendOverlay),
    DECO_CONSTANT(psBlendHardLight),
    DECO_CONSTANT(psBlendSoftLight),
    DECO_CONSTANT(psBlendDifference),
    DECO_CONSTANT(psBlendExclusion),
    DECO_CONSTANT(psBlendColorDodge),
    DECO_CONSTANT(psBlendColorBurn),
    DECO_CONSTANT(psBlendLinearDodge),
    DECO_CONSTANT(psBlendLinearBurn),
    DECO_CONSTANT(psBlendLinearLight),
    DECO_CONSTANT(psBlendVividLight),
    DECO_CONSTANT(psBlendPinLight),
    DECO_CONSTANT(psBlendHardMix),
    DECO_CONSTANT(psBlendLighterColor),
    DECO_CONSTANT(psBlendDarkerColor),
    DECO_CONSTANT(psBlendSubtraction),
    DECO_CONSTANT(psBlendDivide),
};
#undef DECO_CONSTANT

std::string fold(std::string_view s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::span<const NamedConstant> namedConstants() { return kConstants; }

std::optional<int> constantFromName(std::string_view spelling) {
  std::string wanted = fold(spelling);
  for (const auto& c : kConstants) {
    std::string name = fold(c.name);  // "kmodulesaverendercalls"
    std::string_view bare = std::string_view(name).substr(1);
    if (wanted == name || wanted == bare) return c.value;
    if (bare.starts_with("module") && wanted == bare.substr(6)) return c.value;
  }
  return std::nullopt;
}

}  // namespace deco
