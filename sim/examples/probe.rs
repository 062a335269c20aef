//! A quick probe of `sim::robots` on peng-2021 without the CLI: `cargo run --release -p sim
//! --example probe -- POLICY ROBOTS FR RUNS [HEADLAND FURROW]` (POLICY manual, srpt, bab, msa,
//! perfect = MSA without prediction error); env VP, VW, PS override the picking speed, walking
//! speed and fill-time spread, UL the robots' unload time Δt_UL (s),
//! IQ the mean of a picker's station service (s; sd and range in proportion), PICKERS the crew size (25),
//! PRIOR=MEAN,SD,TRAYS every picker's fill-time prior for MSA, STEP the time step (s, 0.5). Prints the Monte Carlo
//! means (seed 1) and, with robots, the mean time between two trays a robot carries
//! ("cycle": robots × block time / carried trays).
use sim::robots::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let policy = args.get(1).map(|s| s.as_str()).unwrap_or("manual");
    let robots: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0);
    let fr: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1.0);
    let runs: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(20);
    let hs: f64 = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(1.5);
    let fs: f64 = args.get(6).and_then(|s| s.parse().ok()).unwrap_or(1.5);
    let p = match policy {
        "manual" => Policy::Manual,
        "srpt" => Policy::Predictive {
            fill_ratio: fr,
            solver: Solver::SrptConvert,
        },
        "bab" => Policy::Predictive {
            fill_ratio: fr,
            solver: Solver::BranchAndBound,
        },
        "msa" => Policy::Msa(MsaSettings {
            fill_ratio: fr,
            ..MsaSettings::PAPER
        }),
        "perfect" => Policy::Msa(MsaSettings {
            fill_ratio: fr,
            bias_fraction: 0.0,
            sigma_s: 0.0,
            location_noise_m: 0.0,
            scenarios: 1,
            ..MsaSettings::PAPER
        }),
        _ => panic!(),
    };
    let c = if robots == 0 {
        Carriers::None
    } else {
        Carriers::Robots {
            count: robots,
            headland_speed_m_per_s: hs,
            furrow_speed_m_per_s: fs,
        }
    };
    let t = std::time::Instant::now();
    let mut crew = peng_2021_crew();
    if let Ok(v) = std::env::var("VP") {
        let v: f64 = v.parse().unwrap();
        crew.pick_speed_m_per_s = Distribution::Normal {
            mean: v,
            sd: v * 0.2,
            min: v * 0.4,
            max: v * 1.6,
        };
    }
    if let Ok(v) = std::env::var("VW") {
        let v: f64 = v.parse().unwrap();
        crew.walk_speed_m_per_s = Distribution::Normal {
            mean: v,
            sd: 0.12,
            min: v - 0.4,
            max: v + 0.4,
        };
    }
    if let Ok(v) = std::env::var("PS") {
        let v: f64 = v.parse().unwrap();
        crew.pick_s = Distribution::Normal {
            mean: 275.5,
            sd: v,
            min: 275.5 - 2.5 * v,
            max: 275.5 + 2.5 * v,
        };
    }
    let mut setup = RunSetup::new(p, c);
    if let Ok(v) = std::env::var("STEP") {
        setup.step_s = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("UL") {
        setup.unload_s = v.parse().unwrap();
    }
    let pickers: usize = std::env::var("PICKERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(25);
    if let Ok(v) = std::env::var("IQ") {
        let v: f64 = v.parse().unwrap();
        crew.queue_s = Distribution::Normal {
            mean: v,
            sd: 0.375 * v,
            min: 0.25 * v,
            max: 2.5 * v,
        };
    }
    if let Ok(v) = std::env::var("PRIOR") {
        let v: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
        crew.fill_prior = Some(FillPrior {
            mean_s: v[0],
            sd_s: v[1],
            trays: v[2] as usize,
        });
    }
    let r = monte_carlo(&Block::peng_2021(), &crew, pickers, &setup, runs, 1, &|| {}).unwrap();
    println!(
        "{policy} r={robots} fr={fr}: fe {:.1} [{:.1},{:.1}] wait {:.1} qwait {:.2} eff {:.3} pooled {:.3} trays {:.0} tph {:.1} block {:.0} rej {:.1} D {:.1} ef {:.1} rp {:.4} cycle {:.1} ({:.2?})",
        r.nonproductive_s.mean,
        r.nonproductive_s.ci95[0],
        r.nonproductive_s.ci95[1],
        r.wait_s.mean,
        r.station_wait_s.mean,
        r.efficiency.mean,
        r.efficiency_pooled.mean,
        r.trays.mean,
        r.trays_per_hour.mean,
        r.block_time_s.mean,
        r.rejected_pct.mean,
        r.distance_m.mean,
        r.productive_s.mean,
        r.relative_precision,
        robots as f64 * r.block_time_s.mean / (r.trays.mean * (1.0 - r.rejected_pct.mean / 100.0)),
        t.elapsed()
    );
}
