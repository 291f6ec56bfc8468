//! The one reader of an agent's `[model]` table: [`read_over`] lays the table's keys over
//! the agent's config for its environment and seed, so that every agent reads its table
//! the same way and says the same things about a bad one.

use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Value};

/// The `[model]` table laid over `base` (the agent's config for this environment and
/// seed, as a JSON object): each key of the table replaces base's value. The keys in
/// `filled` come from `from` (the environment, the run seed) and may not be set; a key
/// that base lacks is unknown. Both errors name the key, start with `context` (`[model]
/// of agent X`) and the second lists the known keys.
pub fn overlay(
    table: &toml::Table,
    mut base: Map<String, Value>,
    filled: &[&str],
    from: &str,
    context: &str,
) -> anyhow::Result<Map<String, Value>> {
    for (key, value) in table {
        if filled.contains(&key.as_str()) {
            anyhow::bail!("{context}: `{key}` comes from {from}; remove it");
        }
        if !base.contains_key(key) {
            let known: Vec<&str> = base
                .keys()
                .map(String::as_str)
                .filter(|k| !filled.contains(k))
                .collect();
            anyhow::bail!(
                "{context}: unknown key `{key}` (known: {})",
                known.join(", ")
            );
        }
        base.insert(key.clone(), serde_json::to_value(value)?);
    }
    Ok(base)
}

/// [`overlay`] on `base` serialised, read back as a `T`.
pub fn read_over<T: Serialize + DeserializeOwned>(
    table: &toml::Table,
    base: &T,
    filled: &[&str],
    from: &str,
    context: &str,
) -> anyhow::Result<T> {
    let fields = object(base, context)?;
    let merged = overlay(table, fields, filled, from, context)?;
    serde_json::from_value(Value::Object(merged)).map_err(|e| anyhow::anyhow!("{context}: {e}"))
}

/// `value` serialised as a JSON object.
pub fn object(value: &impl Serialize, context: &str) -> anyhow::Result<Map<String, Value>> {
    match serde_json::to_value(value)? {
        Value::Object(map) => Ok(map),
        other => anyhow::bail!("{context}: the config serialises to {other}, not a table"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Model {
        size: usize,
        depth: usize,
        gamma: f64,
    }

    fn table(text: &str) -> toml::Table {
        text.parse().unwrap()
    }

    #[test]
    fn the_tables_keys_replace_the_bases_and_the_rest_keep_it() {
        let base = Model {
            size: 8,
            depth: 2,
            gamma: 0.9,
        };
        let got = read_over(&table("depth = 4"), &base, &["size"], "the maze", "[model]").unwrap();
        assert_eq!(
            got,
            Model {
                size: 8,
                depth: 4,
                gamma: 0.9
            }
        );
        let got = read_over(&table("gamma = 1"), &base, &["size"], "the maze", "[model]").unwrap();
        assert_eq!(got.gamma, 1.0, "a TOML integer reads as a float");
    }

    #[test]
    fn a_filled_key_and_an_unknown_key_are_errors_naming_them() {
        let base = Model {
            size: 8,
            depth: 2,
            gamma: 0.9,
        };
        let err = read_over(
            &table("size = 4"),
            &base,
            &["size"],
            "the maze",
            "[model] of agent vin",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            err,
            "[model] of agent vin: `size` comes from the maze; remove it"
        );
        let err = read_over(
            &table("detph = 4"),
            &base,
            &["size"],
            "the maze",
            "[model] of agent vin",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            err,
            "[model] of agent vin: unknown key `detph` (known: depth, gamma)"
        );
        let err = read_over(&table("depth = \"deep\""), &base, &[], "", "[model]")
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("[model]: invalid type"), "{err}");
    }
}
