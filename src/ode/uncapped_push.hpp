// A softened contact whose push-out is not limited by the world's contact max correcting
// velocity (SimulationConfig::contact_max_correcting_vel_m_s).
//
// ODE caps a contact's ERP correction, erp·depth/h, at that velocity so that deep crash
// overlaps do not fling bodies apart. A compliant part modelled as a soft contact (a bump stop)
// must not be capped: past h/erp of depth the cap would turn its spring into a constant speed
// and let it sink further than its rate allows (ode-facts.md). ODE's bounce path is the one
// rhs that skips the cap: with zero restitution and a zero threshold, a closing contact's rhs is
// exactly motionN. So the spring's push moves from soft_erp into motionN, the softness stays in
// soft_cfm, and the row is the same backward-Euler spring-damper at any closing speed.
#pragma once

#include <ode/ode.h>

#include <algorithm>

namespace vde::ode {

// The row's softness is the spring-damper's erp and cfm (suspension_mapping.hpp); the push is
// erp·depth/h for the depth to correct, m.
inline void set_uncapped_spring(dSurfaceParameters& surface, double erp, double cfm, double depth_m, double step_s) {
    surface.mode |= dContactSoftERP | dContactSoftCFM | dContactBounce | dContactMotionN;
    surface.soft_erp = 0.0; // set, not left out: without the flag ODE uses the world's ERP
    surface.soft_cfm = cfm;
    surface.bounce = 0.0;     // no restitution: a closing contact's rhs is motionN exactly
    surface.bounce_vel = 0.0;
    surface.motionN = erp / step_s * std::max(0.0, depth_m);
}

// A contact whose depth is set; the depth inside the world's surface layer is not corrected, as
// for any other contact.
inline void set_uncapped_spring_contact(dContact& c, double erp, double cfm, double step_s, double surface_layer_m) {
    set_uncapped_spring(c.surface, erp, cfm, c.geom.depth - surface_layer_m, step_s);
}

} // namespace vde::ode
