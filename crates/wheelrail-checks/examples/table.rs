//! Print the evaluated check table (markdown) and the runtime.
fn main() {
    let t = std::time::Instant::now();
    let checks = wheelrail_checks::evaluate_all();
    let dt = t.elapsed();
    let verbose = std::env::args().any(|a| a == "-v");
    println!("| id | paper | ours | status | reason |");
    println!("|---|---|---|---|---|");
    for c in &checks {
        println!(
            "| {} | {} | {} | {:?} | {} |",
            c.id, c.paper, c.ours, c.status, c.reason
        );
        if verbose {
            for (k, v) in &c.numbers {
                println!("    {k} = {v:.6e}");
            }
        }
    }
    eprintln!("{} checks in {:?}", checks.len(), dt);
}
