// The RenderAPI.setParameter keys (and kRenderOrder values) that the render layer itself reads
// to build a DisplayList (render/display_list.h): which module drew what, its group, its place in
// the draw order and the handle flags. They belong to the one constant table of the scriptal API
// (engine/constants.h includes this header), kept here so that render needs no engine header.
#pragma once

namespace deco::k {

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
inline constexpr int DecoHandleFlag = 312;
inline constexpr int DecoInactiveHandle = 313;

}  // namespace deco::k
