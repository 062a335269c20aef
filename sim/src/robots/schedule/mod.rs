//! The robots' scheduling problem (Peng 2021 Ch. 2 §3): transport requests as jobs on parallel
//! machines (the robots) with release dates, minimising the sum of completion times
//! (Pm | r_i | Σ C_i). All times are seconds from the decision instant (t = 0).

/// One tray-transport request as a scheduling job (Peng Ch. 2 §3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Job {
    /// The request's id, as the caller numbers them.
    pub id: usize,
    /// Release delay Δt_r (Eq. 10): the earliest a robot may leave the station for it, s from now.
    pub release_s: f64,
    /// Processing time Δt_p (Eq. 7): out, exchange, back and unload, s.
    pub processing_s: f64,
}

/// One job placed on one machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Assignment {
    /// The job's [`Job::id`].
    pub job: usize,
    /// The machine (robot), an index into the availability slice.
    pub machine: usize,
    /// When the robot leaves the station, s from now (≥ release and ≥ the machine's availability).
    pub start_s: f64,
}

/// A schedule of every job given to a scheduler.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Schedule {
    /// One entry per job, in start order.
    pub assignments: Vec<Assignment>,
}
