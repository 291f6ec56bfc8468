//! The committed classic-control table (`docs/results.md`) is rebuilt exactly from the run
//! records committed beside it (`docs/results/records.jsonl`), as `cargo xtask reproduce
//! paper-table --report docs/results.md --report-only` rebuilds it on a fresh clone where no
//! run directory exists; so are the controls (`docs/controls.md`,
//! `docs/controls-pretrained.md`) and the protocol study (`docs/protocol-study.md`). The
//! markdown is compared byte for byte; the plots are redrawn and checked by name (their
//! bytes depend on the fonts the machine has, which place the labels).

use std::path::{Path, PathBuf};

use xlvin_studies::controls::{self, ControlsOptions, Score};
use xlvin_studies::paper_table::{
    self, PAPER_AGENTS, PAPER_ENVS, PaperTableOptions, records_path, report_dir,
};
use xlvin_studies::report_file::ANALYSIS_MARKER;
use xlvin_studies::run_record::RecordFile;
use xlvin_studies::study::Pretraining;
use xlvin_trainer::config::ConfigDir;

/// The names of the SVG files in `dir`, sorted, without those starting with `skip` (when
/// not empty); each must be a non-empty SVG document.
fn svgs(dir: &Path, skip: &str) -> Vec<String> {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if !name.ends_with(".svg") || (!skip.is_empty() && name.starts_with(skip)) {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(text.starts_with("<svg") && text.len() > 1000, "{name}");
        names.push(name);
    }
    names.sort();
    names
}

/// The committed report `docs/<name>`: its path, its generated part (before the analysis
/// marker) and the command it names (its first code span).
fn committed(name: &str) -> (PathBuf, String, String) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let generated = text[..text.find(ANALYSIS_MARKER).expect("the analysis marker")].to_string();
    let command = generated
        .split('`')
        .nth(1)
        .expect("the report names its command")
        .to_string();
    (path, generated, command)
}

#[test]
fn the_committed_table_is_rebuilt_exactly_from_its_committed_records() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (committed, generated, command) = committed("results.md");
    let (generated, command) = (generated.as_str(), command.as_str());
    // The command the report names: the default table, written to docs/results.md.
    assert!(
        command.starts_with("cargo xtask reproduce paper-table --report docs/results.md"),
        "{command}"
    );
    let records = RecordFile::load(&records_path(&committed)).unwrap();
    assert!(!records.is_empty());
    let opts = PaperTableOptions {
        envs: PAPER_ENVS.iter().map(|s| s.to_string()).collect(),
        agents: PAPER_AGENTS.to_vec(),
        seeds: None,
        out: root.join("runs/no-such-directory"),
        overrides: vec![],
        configs: ConfigDir::workspace(),
    };
    let table = paper_table::table_from_records(&opts, records.clone());
    let scratch = xlvin_testkit::scratch_dir("paper-table-rebuild");
    let rebuilt = scratch.join("results.md");
    paper_table::write_table_markdown(&table, &rebuilt, command).unwrap();
    let rebuilt_text = std::fs::read_to_string(&rebuilt).unwrap();
    assert_eq!(
        &rebuilt_text[..rebuilt_text.find(ANALYSIS_MARKER).unwrap()],
        generated
    );
    // The records written back are the committed ones; the plots are the committed ones.
    assert_eq!(RecordFile::load(&records_path(&rebuilt)).unwrap(), records);
    assert_eq!(
        svgs(&report_dir(&rebuilt), ""),
        svgs(&report_dir(&committed), "protocol-")
    );
    std::fs::remove_dir_all(&scratch).unwrap();
}

/// The committed controls report `docs/<name>`, made by `command` over `envs` under
/// `pretraining`, rebuilt from its committed records.
fn check_controls(name: &str, expected_command: &str, envs: &[&str], pretraining: Pretraining) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (committed, generated, command) = committed(name);
    assert_eq!(command, expected_command);
    let records = RecordFile::load(&records_path(&committed)).unwrap();
    let opts = ControlsOptions {
        table: PaperTableOptions {
            envs: envs.iter().map(|e| e.to_string()).collect(),
            agents: vec![],
            seeds: None,
            out: root.join("runs/no-such-directory"),
            overrides: vec![],
            configs: ConfigDir::workspace(),
        },
        pretraining,
        score: Score::BestReevaluated,
    };
    let report = controls::controls_from_records(&opts, records);
    assert_eq!(
        controls::markdown(&report, &committed, &command) + "\n",
        generated
    );
}

#[test]
fn the_committed_controls_are_rebuilt_exactly_from_their_committed_records() {
    check_controls(
        "controls.md",
        "cargo xtask reproduce controls --envs CartPole-v0,LunarLander-v3 --pretraining none --score best-reevaluated --report docs/controls.md",
        &["CartPole-v0", "LunarLander-v3"],
        Pretraining::None,
    );
    check_controls(
        "controls-pretrained.md",
        "cargo xtask reproduce controls --pretraining shared --score best-reevaluated --report docs/controls-pretrained.md",
        &["CartPole-v0"],
        Pretraining::Shared,
    );
}

#[test]
fn the_committed_protocol_study_is_rebuilt_exactly_from_its_committed_records() {
    use xlvin_studies::study::{self, DEFAULT_SEEDS, STUDY_AGENTS, StudyOptions};
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let (committed, generated, command) = committed("protocol-study.md");
    assert_eq!(
        command,
        "cargo xtask reproduce cartpole-protocol --report docs/protocol-study.md"
    );
    let records = RecordFile::load(&records_path(&committed)).unwrap();
    let opts = StudyOptions {
        agents: STUDY_AGENTS.to_vec(),
        seeds: DEFAULT_SEEDS.collect(),
        out: root.join("runs/no-such-directory"),
        overrides: vec![],
        configs: ConfigDir::workspace(),
    };
    let report = study::report_from_records(&opts, records);
    let scratch = xlvin_testkit::scratch_dir("protocol-study-rebuild");
    let rebuilt = scratch.join("protocol-study.md");
    study::write_study_markdown(&report, &rebuilt, &command, &opts.seeds).unwrap();
    let text = std::fs::read_to_string(&rebuilt).unwrap();
    assert_eq!(&text[..text.find(ANALYSIS_MARKER).unwrap()], generated);
    // Its four plots (`docs/results/protocol-*.svg`, beside the table's).
    let drawn = svgs(&scratch.join("results"), "");
    assert_eq!(drawn.len(), 4);
    assert!(
        drawn.iter().all(|n| n.starts_with("protocol-")),
        "{drawn:?}"
    );
    let committed_plots: Vec<String> = svgs(&committed.with_file_name("results"), "")
        .into_iter()
        .filter(|n| n.starts_with("protocol-"))
        .collect();
    assert_eq!(drawn, committed_plots);
    std::fs::remove_dir_all(&scratch).unwrap();
}
