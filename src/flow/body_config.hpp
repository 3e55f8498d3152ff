// The [flow.body] section of the flow job (docs/case-reference.md): a rigid body moved by the
// flow's loads, driving the blocks of [flow.motion] blocks.
#pragma once

#include <memory>
#include <string>

#include "flow/body_coupling.hpp"
#include "flow/flow_config.hpp"

namespace carena {
class Case;
}

namespace carena::flow {

/// The body of [flow.body], or null when it is not enabled. Throws carena::InputError naming
/// the key when the body cannot move (no free degree of freedom, no wall patch, no blocks), or
/// when a prescribed [flow.motion] velocity is given as well.
/// A target CFL (a varying dt) is an error too.
std::shared_ptr<BodyCoupling> read_body(Case& config, const FlowCaseSpec& spec);

/// The [[flow.frame]] sections as further motions of their blocks (indices into `grid`, the
/// user's grid), after the body's, which `spec.settings.motion` holds (their parent); appends
/// what a checkpoint depends on to `state_text`. Also checks that the body's patches lie on
/// blocks it carries, directly or through its frames. Throws carena::InputError naming the key.
std::vector<FlowSettings::BlockMotion> read_frames(Case& config, const FlowCaseSpec& spec,
                                                   const grid::Grid& grid, bool body,
                                                   std::string& state_text);

/// What a checkpoint's state depends on (mass properties, springs, loads, free degrees of
/// freedom, patches), for the restart hash.
std::string body_state_text(const BodyCoupling& body);

}  // namespace carena::flow
