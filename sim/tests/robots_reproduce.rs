//! Peng 2021's findings on the peng-2021 block, asserted only where they hold, with few runs:
//! every run shares its seeds with the others (common random numbers), and the differences
//! asserted are many times the run-to-run spread (the 95 % intervals of 10–20-run means are
//! ±0.1–0.5 s for non-productive time and ±0.002 for efficiency; see RESULTS.md for the full
//! 100-run figures and their commands).

use sim::robots::{
    Block, Carriers, MsaSettings, PENG_2021_PICKERS, Policy, RobotsReport, RunSetup, Solver,
    monte_carlo, peng_2021_crew,
};

fn report(policy: Policy, carriers: Carriers, runs: usize) -> RobotsReport {
    monte_carlo(
        &Block::peng_2021(),
        &peng_2021_crew(),
        PENG_2021_PICKERS,
        &RunSetup::new(policy, carriers),
        runs,
        1,
        &|| {},
    )
    .unwrap()
}

fn robots(count: usize, headland: f64, furrow: f64) -> Carriers {
    Carriers::Robots {
        count,
        headland_speed_m_per_s: headland,
        furrow_speed_m_per_s: furrow,
    }
}

fn srpt(fill_ratio: f64) -> Policy {
    Policy::Predictive {
        fill_ratio,
        solver: Solver::SrptConvert,
    }
}

#[test]
fn chapter_2_at_1_5_m_per_s_robots_beat_manual_from_four_and_plateau() {
    // Two runs: the gaps asserted are tens of seconds; a two-run mean of the non-productive
    // time is within about ±1 s of the 100-run mean.
    let manual = report(Policy::Manual, Carriers::None, 2);
    let three = report(Policy::REACTIVE, robots(3, 1.5, 1.5), 2);
    assert!(three.nonproductive_s.mean > manual.nonproductive_s.mean + 50.0);
    let reactive = report(Policy::REACTIVE, robots(12, 1.5, 1.5), 2);
    // Peng: the plateau at 29.9 s (simulated), 31.1 s by Eq. 22 (D̄ / v_r + Δt_L).
    assert!(
        (28.0..=34.0).contains(&reactive.nonproductive_s.mean),
        "{reactive:?}"
    );
    let early = report(srpt(0.8), robots(12, 1.5, 1.5), 2);
    let late = report(srpt(0.95), robots(12, 1.5, 1.5), 2);
    let earlier = report(srpt(0.6), robots(12, 1.5, 1.5), 2);
    // Peng: 5.3 s at FR 0.8 (ours is higher, about 8 s: see RESULTS.md), 15.5 s at FR 0.95.
    assert!(early.nonproductive_s.mean < 10.0, "{early:?}");
    assert!(early.nonproductive_s.mean < late.nonproductive_s.mean - 5.0);
    assert!(late.nonproductive_s.mean < reactive.nonproductive_s.mean - 5.0);
    // FR below 0.8 is no better than 0.8 (Eq. A.8's threshold is about 0.82 here).
    assert!((earlier.nonproductive_s.mean - early.nonproductive_s.mean).abs() < 1.0);
    // Efficiency gains of about 15 % and 24 % read as relative to all-manual.
    let gain = |r: &RobotsReport| r.efficiency.mean / manual.efficiency.mean - 1.0;
    assert!(
        (0.12..0.18).contains(&gain(&reactive)),
        "{}",
        gain(&reactive)
    );
    assert!((0.20..0.27).contains(&gain(&early)), "{}", gain(&early));
}

#[test]
fn chapter_3_at_slow_robots_rejection_and_msa_pay() {
    // 0.4 m/s on the headland, 1.2 m/s in furrows, FR 0.7, 8 robots (Peng Ch. 3 §5–6). Three
    // runs each: efficiencies differ by ≥ 0.05 where asserted, their spread is ≈ 0.002.
    let manual = report(Policy::Manual, Carriers::None, 3);
    let perfect = Policy::Msa(MsaSettings {
        scenarios: 1,
        bias_fraction: 0.0,
        sigma_s: 0.0,
        location_noise_m: 0.0,
        ..MsaSettings::PAPER
    });
    let slow = robots(8, 0.4, 1.2);
    let no_rejection = report(srpt(0.7), slow, 3);
    let with_rejection = report(perfect, slow, 3);
    let msa = report(Policy::Msa(MsaSettings::PAPER), slow, 3);
    assert!(with_rejection.efficiency.mean > no_rejection.efficiency.mean + 0.03);
    // MSA more than 8 % over all-manual, and within a few per cent of perfect prediction.
    assert!(
        msa.efficiency.mean > 1.08 * manual.efficiency.mean,
        "{msa:?}"
    );
    assert!(msa.efficiency.mean > 0.97 * with_rejection.efficiency.mean);
    assert!(msa.rejected_pct.mean > 0.0);
}
