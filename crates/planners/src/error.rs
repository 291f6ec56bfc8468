//! The crate's one error: an invalid configuration.

/// A planner configuration that cannot be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PlannerError {
    /// A setting out of range; the message names it, its value and what it must be
    /// (`vin.k = 0 must be at least 1`).
    #[error("{0}")]
    Config(String),
}

/// `Err` naming `field = value` when `value` is zero.
pub(crate) fn at_least_one(planner: &str, field: &str, value: usize) -> Result<(), PlannerError> {
    if value == 0 {
        Err(PlannerError::Config(format!(
            "{planner}.{field} = 0 must be at least 1"
        )))
    } else {
        Ok(())
    }
}

/// `Err` naming `field = value` and what the value is (`what`) when `value` is not a
/// finite positive number.
pub(crate) fn positive(
    planner: &str,
    field: &str,
    value: f32,
    what: &str,
) -> Result<(), PlannerError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PlannerError::Config(format!(
            "{planner}.{field} = {value} must be a positive number ({what})"
        )))
    }
}
