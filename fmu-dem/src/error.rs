//! `DemError`: every way the DEM can refuse a configuration or stop a run, each message naming
//! the field, file, tool, particle or step concerned and what is wrong.

use std::path::PathBuf;

/// Errors of the DEM crate.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DemError {
    /// A numeric configuration value is outside its allowed range.
    #[error("invalid value for `{field}`: {value} ({reason})")]
    InvalidParameter {
        /// Dotted field name, e.g. `soil.youngs_modulus`.
        field: String,
        /// The offending value.
        value: f64,
        /// What the allowed range is.
        reason: String,
    },
    /// A configuration is inconsistent (not a single out-of-range number).
    #[error("invalid configuration `{field}`: {reason}")]
    InvalidConfig {
        /// Dotted field name.
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// `set_param` was given a name that is not in `Scenario::param_names()`.
    #[error("unknown parameter `{0}` (see Scenario::param_names for the settable ones)")]
    UnknownParameter(String),
    /// The scenario TOML text could not be parsed (the message names the key and line).
    #[error("scenario TOML: {0}")]
    ScenarioToml(String),
    /// A scenario file could not be read or parsed.
    #[error("scenario file `{path}`: {message}")]
    ScenarioFile {
        /// The file.
        path: PathBuf,
        /// What went wrong (I/O, parse or validation message).
        message: String,
    },
    /// The time step exceeds the allowed fraction of the Rayleigh time.
    #[error(
        "time step dt = {dt:.4e} s is {fraction:.3} of the Rayleigh time T_R = {rayleigh:.4e} s \
         (smallest particle radius {radius} m); the limit is {limit} T_R = {max_dt:.4e} s"
    )]
    TimeStepTooLarge {
        /// Requested time step [s].
        dt: f64,
        /// dt / T_R.
        fraction: f64,
        /// Rayleigh time of the smallest particle [s].
        rayleigh: f64,
        /// Smallest particle radius [m].
        radius: f64,
        /// Allowed fraction of T_R.
        limit: f64,
        /// Largest allowed dt [s].
        max_dt: f64,
    },
    /// The time step exceeds the allowed fraction of a pair's Hertz contact time at the current
    /// impact speed (`impact_time.rs`).
    #[error(
        "step {step} (t = {time} s): the {pair} meet at up to {speed:.3} m/s, where their Hertz contact lasts \
         t_H = {hertz_time:.4e} s; dt = {dt:.4e} s is {fraction:.3} of it, above the limit {limit} (fewer than \
         {min_steps} steps per impact): reduce dt, or the speeds (max_speed bounds only a blow-up)",
         min_steps = (1.0 / limit).round()
    )]
    ImpactTimeStep {
        /// Step counter.
        step: u64,
        /// Simulation time [s].
        time: f64,
        /// The pair (materials and body).
        pair: String,
        /// Relative impact speed bound [m/s].
        speed: f64,
        /// Hertz contact time at that speed [s].
        hertz_time: f64,
        /// Time step [s].
        dt: f64,
        /// dt / t_H.
        fraction: f64,
        /// Allowed fraction of t_H.
        limit: f64,
    },
    /// A particle's state became NaN or infinite.
    #[error("step {step} (t = {time} s): particle id {particle} has a non-finite state (pos {pos:?}, vel {vel:?})")]
    NonFinite {
        /// Step counter at which it was detected.
        step: u64,
        /// Simulation time [s].
        time: f64,
        /// Particle id.
        particle: u32,
        /// Position [m].
        pos: [f64; 3],
        /// Velocity [m/s].
        vel: [f64; 3],
    },
    /// A particle moves faster than the configured bound (blow-up detection).
    #[error(
        "step {step} (t = {time} s): particle id {particle} speed {speed:.4} m/s exceeds max_speed = {limit} m/s \
         at x = [{:.4}, {:.4}, {:.4}] m (radius {radius:.4} m; touching {touching}) \
         (blow-up? reduce dt or check overlaps)",
        pos[0], pos[1], pos[2]
    )]
    SpeedLimit {
        /// Step counter.
        step: u64,
        /// Simulation time [s].
        time: f64,
        /// Particle id.
        particle: u32,
        /// Its speed [m/s].
        speed: f64,
        /// The configured bound [m/s].
        limit: f64,
        /// Its position [m].
        pos: [f64; 3],
        /// Its radius [m].
        radius: f64,
        /// The bodies it touched in the step's contact pass (with the number of contacts with
        /// each) and the number of particles it overlaps, in words.
        touching: String,
    },
    /// A tool index does not exist.
    #[error("unknown tool index {index} (the world has {count} tools)")]
    UnknownTool {
        /// The index asked for.
        index: usize,
        /// Number of tools.
        count: usize,
    },
    /// A wall index does not exist.
    #[error("unknown wall index {index} (the world has {count} walls)")]
    UnknownWall {
        /// The index asked for.
        index: usize,
        /// Number of walls.
        count: usize,
    },
    /// Tool motion input rejected.
    #[error("tool `{tool}`: input `{field}` {reason}")]
    InvalidToolMotion {
        /// Tool name.
        tool: String,
        /// Which input (`pos`, `quat`, `vel`, `omega`).
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// An advance was asked for with a bad duration.
    #[error("advance: step size h = {h} s {reason}")]
    InvalidStepSize {
        /// The requested h [s].
        h: f64,
        /// What is wrong.
        reason: String,
    },
    /// A saved bed file is unreadable, corrupt, truncated or of another version.
    #[error("bed file `{path}`: {reason}")]
    BedFile {
        /// The file.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// Saving or restoring the world state failed.
    #[error("world state {action} failed: {message}")]
    State {
        /// `serialize` or `deserialize`.
        action: &'static str,
        /// The serializer's message.
        message: String,
    },
}

impl DemError {
    /// Shorthand for [`DemError::InvalidParameter`].
    pub fn param(field: impl Into<String>, value: f64, reason: impl Into<String>) -> Self {
        DemError::InvalidParameter { field: field.into(), value, reason: reason.into() }
    }

    /// Shorthand for [`DemError::InvalidConfig`].
    pub fn config(field: impl Into<String>, reason: impl Into<String>) -> Self {
        DemError::InvalidConfig { field: field.into(), reason: reason.into() }
    }
}
