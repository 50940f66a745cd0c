//! `drape envs`: list the registered environment ids.

use drape_envs::registry;

/// Prints every id with its horizon and a one-line description.
pub fn run() {
    println!("{:<26} {:>7}  description", "id", "horizon");
    for s in registry() {
        println!("{:<26} {:>7}  {}", s.id, s.task.horizon, s.description);
    }
}
