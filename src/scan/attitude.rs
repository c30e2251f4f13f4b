//! Attitude (IMU) and altitude readings.

/// Roll and pitch of the base frame w.r.t. gravity (rad), as an IMU estimates them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Attitude {
    /// Measurement time (s).
    pub stamp: f64,
    /// Rotation about the base x axis (rad).
    pub roll: f64,
    /// Rotation about the base y axis (rad).
    pub pitch: f64,
    /// Optional absolute yaw (rad), e.g. from a magnetometer.
    pub yaw: Option<f64>,
    /// Optional yaw rate about the map z axis (rad/s).
    pub yaw_rate: Option<f64>,
}

/// What an altitude reading measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AltitudeKind {
    /// A range (m) along the base's downward axis to the surface below (ultrasonic, laser);
    /// tilted with the vehicle, so z ≈ r·cos(roll)·cos(pitch) over flat ground.
    DownwardRange,
    /// The height z of the base origin in the map frame (m), e.g. from a barometer fused upstream.
    Z,
}

/// One altitude reading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Altitude {
    /// Measurement time (s).
    pub stamp: f64,
    /// Reading (m); meaning given by `kind`.
    pub value: f64,
    /// What `value` measures.
    pub kind: AltitudeKind,
}
