// SVG target: writes a Scene as one SVG document, fitted by View (view.h), its geometry
// converted by PathCanvas (path_canvas.h). It draws the scene's DisplayList
// (render/display_list.h): in kRenderOrder's order, handles only with OutputOptions::handles.
//
// Structure: <svg width height viewBox="0 0 width height" stroke-linecap="round"> (the cap is
// inherited by every element), an optional background <rect>, <defs> with one
// <symbol id="instance-N" overflow="visible"> for each instance the frame draws (numbered from 1
// in order of first use; content in the instance's local coordinates, strokes with
// vector-effect="non-scaling-stroke" so line widths stay output pixels, instances nested inside
// drawn in place), then the frame in document order: <g id="module-ID"> for each
// BeginModule/EndModule pair (the k-th repeat of an id in one frame is "module-ID-k"),
// <path> for every primitive but exact circles (<circle>), and
// <use href="#instance-N" transform="matrix(a b c d e f)"/> for a DrawInstance (view × current
// transform). A DrawInstance whose transform maps z into the image plane, which a 2D matrix
// cannot express, is drawn in place instead. An image (RenderAPI::image) is
// <use href="#image-N" transform="matrix(…)"/>, with style="mix-blend-mode:…" for a
// kpsPatternBlendMode CSS has (the W3C modes; the others are drawn as Normal), referring to
// <image id="image-N" width height href="data:image/png;base64,…"/> in <defs> (after the
// symbols): each distinct tinted image once (render/tinted_images.h), as 8-bit PNG.
//
// Attributes: stroke (#rrggbb) and stroke-width when the stroke is visible, fill (#rrggbb, or
// none when its alpha is 0 or the shape is open), stroke-opacity and fill-opacity when below 1.
// Numbers: fixed-point without locale, trailing zeros trimmed, never "-0"; output pixels with
// at most 3 decimals, and with at most 6 the quantities that are not pixels (the linear part
// a b c d of a <use> matrix and the coordinates inside symbols), since their rounding error is
// multiplied on the way out. The same Scene and options give byte-identical output.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "render/scene.h"
#include "render/view.h"

namespace deco {

// Where writeSvg puts the document: its text in order, in pieces of up to 64 KiB (or one larger
// piece: the frame, when the frame draws instances or images, whose <defs> come before it).
using SvgSink = std::function<void(std::string_view)>;

// Writes the document to `sink` as it is made, without holding it whole when the frame draws no
// instance and no image. Throws std::invalid_argument for bad options (View) and
// CommandStreamError for a malformed scene, possibly after some text went to the sink.
void writeSvg(const Scene& scene, const OutputOptions& options, const SvgSink& sink);

// The document as one string; throws as writeSvg.
std::string renderSvg(const Scene& scene, const OutputOptions& options);

// A number as the SVG writer formats it (see Numbers above): fixed-point with at most
// `decimals` decimals, rounded as std::to_chars does, trailing zeros trimmed, never "-0".
std::string formatSvgNumber(double v, int decimals);

}  // namespace deco
