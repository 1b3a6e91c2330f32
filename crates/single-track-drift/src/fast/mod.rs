//! Optimizations: code that computes what the plain step computes, bit for bit, faster.
//!
//! - [`lanes`]: the batch's lane kernel, blocks of vehicles stepped side by side through the
//!   integrator's own stage text ([`crate::scheme::ark_step`]) on [`kinetics2d_math::Lanes`],
//!   the lanes it does not cover stepped again by the scalar sub-step. Equal to the scalar
//!   step bit for bit: `tests/harnesses.rs::batch_equals_scalar_bit_for_bit` (the test kit's
//!   harness: every agent, every state field by `to_bits`, both backends, remainder sub-steps;
//!   cruising, launching, braking to a stop, spinning wheels, out-of-range speeds) and `tests/batch_lanes.rs`
//!   (every lane width, blocks where every lane takes the fallback, the split or a crossing).

pub(crate) mod lanes;
