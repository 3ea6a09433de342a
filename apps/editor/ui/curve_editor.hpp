#pragma once
/// Editing keyed curves and gradients (mote/render/curve.hpp) in place.
///
/// Curve: the keys over t in [0, 1] (x) and their values (y). Drag a key to
/// move it (it stays between its neighbours, so the keys stay sorted);
/// double-click empty space to add a key there; right-click a key to delete
/// it. The selected key's t and value can also be typed below the curve.
/// Gradient: a colour strip with a marker per key under it; drag markers,
/// double-click to add a key of the colour already there, right-click to
/// delete, and pick the selected key's colour below.

#include "mote/render/curve.hpp"

namespace mote::editor::ui {

struct CurveEdit {
    bool changed = false;  ///< the keys changed this frame
    bool ended = false;    ///< a gesture (drag, add, delete, typing) finished
};

/// `lo` .. `hi` is the value range shown; keys are kept inside it. An empty
/// curve shows its constant 1.
CurveEdit curve_editor(const char* id, render::Curve& curve, float lo, float hi);
CurveEdit gradient_editor(const char* id, render::Gradient& gradient);

}  // namespace mote::editor::ui
