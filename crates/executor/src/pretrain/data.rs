//! The supervised data of pretraining: graphs with their exact value-iteration traces,
//! and the host arrays of a minibatch of (graph, VI step) samples.

use crate::ExecutorError;
use crate::model::GraphBatch;
use rand::Rng;
use xlvin_graph::{GraphKind, Mdp, ViConfig, ViTrace, value_iteration};

/// Graphs with their exact VI traces.
#[derive(Debug, Clone)]
pub struct ViDataset {
    /// The graphs.
    pub graphs: Vec<Mdp>,
    /// Their VI traces.
    pub traces: Vec<ViTrace>,
    /// Discount used.
    pub gamma: f64,
}

impl ViDataset {
    /// Solves `graphs` exactly.
    pub fn from_graphs(graphs: Vec<Mdp>, vi: &ViConfig) -> Result<Self, ExecutorError> {
        let traces = graphs
            .iter()
            .map(|g| value_iteration(g, vi))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            graphs,
            traces,
            gamma: vi.gamma,
        })
    }

    /// Draws `count` graphs of `kind` and solves them (solving draws nothing from `rng`).
    pub fn generate<R: Rng + ?Sized>(
        kind: &GraphKind,
        count: usize,
        vi: &ViConfig,
        rng: &mut R,
    ) -> Result<Self, ExecutorError> {
        Self::from_graphs(kind.generate_many(count, rng)?, vi)
    }

    /// All supervised samples `(graph, t)`: input `v_t`, target `v_{t+1} - v_t`.
    pub fn samples(&self) -> Vec<(usize, usize)> {
        self.traces
            .iter()
            .enumerate()
            .flat_map(|(g, tr)| (0..tr.steps()).map(move |t| (g, t)))
            .collect()
    }

    /// Most VI steps of any graph.
    pub fn max_steps(&self) -> usize {
        self.traces.iter().map(ViTrace::steps).max().unwrap_or(0)
    }

    /// Host arrays of a minibatch: the graph layout, `v_t` and the target delta.
    pub fn batch(
        &self,
        samples: &[(usize, usize)],
    ) -> Result<(GraphBatch, Vec<f32>, Vec<f32>), ExecutorError> {
        let refs: Vec<&Mdp> = samples.iter().map(|&(g, _)| &self.graphs[g]).collect();
        let gb = GraphBatch::new(&refs, self.gamma)?;
        let mut v = Vec::with_capacity(gb.num_states);
        let mut target = Vec::with_capacity(gb.num_states);
        for &(g, t) in samples {
            let tr = &self.traces[g];
            let (now, next) = (tr.iterate(t), tr.iterate(t + 1));
            v.extend(now.iter().map(|&x| x as f32));
            target.extend(next.iter().zip(now).map(|(&b, &a)| (b - a) as f32));
        }
        Ok((gb, v, target))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand::rngs::StdRng;
    use xlvin_graph::RandomDeterministic;

    #[test]
    fn batch_targets_are_vi_differences() {
        let mut rng = StdRng::seed_from_u64(0);
        let kind = GraphKind::Random(RandomDeterministic {
            num_states: 4,
            num_actions: 2,
        });
        let d = ViDataset::generate(&kind, 2, &ViConfig::default(), &mut rng).unwrap();
        let (gb, v, target) = d.batch(&[(1, 0), (0, 3)]).unwrap();
        assert_eq!(gb.num_states, 8);
        // Step 0: v_0 = 0 and the target is v_1 = max_a R(s, a).
        assert!(v[..4].iter().all(|&x| x == 0.0));
        for (s, &y) in target.iter().take(4).enumerate() {
            let best = d.graphs[1].reward(s, 0).max(d.graphs[1].reward(s, 1));
            assert!((f64::from(y) - best).abs() < 1e-6);
        }
        let tr = &d.traces[0];
        assert!((f64::from(target[5]) - (tr.iterate(4)[1] - tr.iterate(3)[1])).abs() < 1e-6);
    }
}
