//! A generated report with a written analysis under it: [`write_keeping_analysis`] writes
//! the generated part and keeps everything from [`ANALYSIS_MARKER`] on in the file it
//! replaces, so that regenerating a report never loses what was written about it.

use std::path::Path;

use anyhow::Context;

/// The line that starts a report's written analysis: everything from it on in an existing
/// report is kept when the report is regenerated.
pub const ANALYSIS_MARKER: &str = "<!-- analysis: kept when the report is regenerated -->";

/// Writes `generated` to `path`, followed by the analysis of the file it replaces (from
/// [`ANALYSIS_MARKER`] on), or by the marker alone when there is no such file or it has no
/// marker.
pub fn write_keeping_analysis(path: &Path, generated: &str) -> anyhow::Result<()> {
    let kept = std::fs::read_to_string(path)
        .ok()
        .and_then(|old| old.find(ANALYSIS_MARKER).map(|i| old[i..].to_string()))
        .unwrap_or_else(|| format!("{ANALYSIS_MARKER}\n"));
    std::fs::write(path, format!("{generated}{kept}"))
        .with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_analysis_under_the_marker_survives_and_a_new_file_gets_the_marker() {
        let dir = std::env::temp_dir().join(format!("xlvin-report-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("report.md");
        let _ = std::fs::remove_file(&path);
        write_keeping_analysis(&path, "table 1\n").unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            format!("table 1\n{ANALYSIS_MARKER}\n")
        );
        let written = format!("table 1\n{ANALYSIS_MARKER}\nwhat the table shows\n");
        std::fs::write(&path, written).unwrap();
        write_keeping_analysis(&path, "table 2\n").unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            format!("table 2\n{ANALYSIS_MARKER}\nwhat the table shows\n")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
