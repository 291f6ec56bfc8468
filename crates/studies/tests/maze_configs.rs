//! Every shipped maze config is a cell of the continual-maze experiment and its `[model]`
//! table checks against its maze.

use xlvin_trainer::config::{ConfigDir, ExperimentConfig};
use xlvin_trainer::envs::EnvSource;

#[test]
fn every_shipped_maze_config_loads_and_its_model_table_checks() {
    use xlvin_studies::maze_study::{MAZE_SIZES, MazeCell, MazeEntrant};
    let configs = ConfigDir::workspace();
    let cells = MazeCell::all(&MazeEntrant::shipped(&configs).unwrap(), &MAZE_SIZES);
    for cell in &cells {
        let path = configs.path().join(cell.config());
        let name = path.display();
        let cfg = ExperimentConfig::load(&path, &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(cfg.env, format!("Maze{n}x{n}-v0", n = cell.size));
        let env = EnvSource::new(&cfg, &configs).unwrap_or_else(|e| panic!("{name}: {e:#}"));
        xlvin_trainer::agent::check_model_table(&cfg, &env)
            .unwrap_or_else(|e| panic!("{name}: {e:#}"));
    }
    // Every agent file in configs/maze is one of the experiment's cells (the others are the
    // protocol layers they extend).
    let mut agent_files = 0;
    for entry in std::fs::read_dir(configs.path().join("maze")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if !["8x8-quick.toml", "16x16-quick.toml", "entrants.toml"].contains(&name.as_str()) {
            agent_files += 1;
            assert!(
                cells.iter().any(|c| c.config().ends_with(&name)),
                "configs/maze/{name} is no cell of the maze experiment"
            );
        }
    }
    assert_eq!(agent_files, cells.len());
}
