use relay_planner::model::Scenario;
use relay_planner::planner::{plan, Design};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let t: f64 = args.get(1).and_then(|x| x.parse().ok()).unwrap_or(300.0);
    let d: Design = args
        .get(2)
        .and_then(|x| x.parse().ok())
        .unwrap_or(Design::Proposed);
    let mut s = Scenario::paper();
    s.horizon_s = t;
    s.multi_start = args.get(3).map(|x| x == "multi").unwrap_or(false);
    let t0 = std::time::Instant::now();
    match plan(&s, d) {
        Ok(o) => {
            println!(
                "T={t} {d} start={} SEE={:.4} kbit/J iters={} time={:.2}s",
                o.start,
                o.evaluation.see_bits_per_joule / 1e3,
                o.iterations,
                t0.elapsed().as_secs_f64()
            );
            let h: Vec<String> = o
                .history
                .iter()
                .step_by(5)
                .map(|x| format!("{:.3}", x / 1e3))
                .collect();
            println!("history: {}", h.join(" "));
        }
        Err(e) => println!("error: {e}"),
    }
}
