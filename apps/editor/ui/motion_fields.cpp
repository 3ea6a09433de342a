// The fields of a scripted motion (ParentMotion), shared by an instance's
// parent (hierarchy_window.cpp) and a world collider (collider_list.cpp):
// only the chosen type's fields are drawn.

#include "field_widgets.hpp"

namespace mote::editor::ui {

void motion_fields(Form& form, ParentMotion& motion, const char* note) {
    form.combo("Motion", "motion.type", motion.type, {"none", "circle", "line"}, {"", "", note});
    switch (motion.type) {
        case ParentMotion::Type::none: break;
        case ParentMotion::Type::circle:
            form.drag("Center", "motion.center", motion.center, {"m", "finite"}, 0.02f);
            form.drag("Radius", "motion.radius", motion.radius, {"m", "> 0"}, 0.01f, 0.0f, 1000.0f);
            form.degrees("Angular speed", "motion.angular_speed", motion.angular_speed,
                         {"deg/s (rad/s in code)", "finite", "counter-clockwise about the axis"}, 1.0f);
            form.drag("Axis", "motion.axis", motion.axis, {"", "non-zero, normalised on use"}, 0.01f);
            form.degrees("Phase", "motion.phase", motion.phase, {"degrees", "finite", "angle at time 0"}, 1.0f);
            break;
        case ParentMotion::Type::line:
            form.drag("From", "motion.from", motion.from, {"m", "finite", "position at time 0"}, 0.02f);
            form.drag("To", "motion.to", motion.to, {"m", "finite"}, 0.02f);
            form.drag("Period", "motion.period", motion.period, {"s", "> 0", "time from From to To"}, 0.01f, 0.0f,
                      1000.0f);
            form.checkbox("Ping-pong", "motion.ping_pong", motion.ping_pong,
                          {"", "", "come back to From; otherwise jump back and repeat"});
            break;
    }
}

}  // namespace mote::editor::ui
