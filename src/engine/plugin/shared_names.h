/* Names and error codes the C++ plugin shares with the Python driver, defined once on
 * this side (the Python side: src/engine/plugin_abi.py; tests/test_plugin_abi.py reads
 * this header and checks that the two agree entry for entry).  No other plugin source
 * spells these strings out. */
#ifndef HM2D_SHARED_NAMES_H
#define HM2D_SHARED_NAMES_H

namespace hm2d::names {

inline constexpr char PAIR_STYLE[] = "hertz/mindlin/2d";
inline constexpr char HISTORY_FIX_STYLE[] = "hm2d/history";    // the companion fix's style
inline constexpr char HISTORY_FIX[] = "HM2D_HISTORY";          // ID of the fix property/atom
inline constexpr char PARTNER_ARRAY[] = "hm2d_partner";        // per-atom: partner tags
inline constexpr char TANGENTIAL_ARRAY[] = "hm2d_tangential_displacement";    // per-atom: Dt
inline constexpr int MAXCONTACT = 16;                          // contacts per grain in the history
// internal variable where each stability check passed stores the Hertz collision time
inline constexpr char COLLISION_TIME_VARIABLE[] = "hm2d_collision_time";

// Error codes: the first word of each refusal's message, which the driver matches
// (never the prose after it, which may be reworded).
inline constexpr char TIMESTEP_REFUSAL[] = "HM2D-TIMESTEP";      // dt too large for the overlaps
inline constexpr char RUNAWAY_OVERLAP[] = "HM2D-OVERLAP";        // overlap / radius > max_overlap
inline constexpr char NONFINITE_FORCE[] = "HM2D-NONFINITE";      // a force became inf or nan

}    // namespace hm2d::names

#endif
