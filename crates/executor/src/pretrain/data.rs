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

    /// Host arrays of a minibatch for the chained loss of `steps` executor steps: the
    /// graph layout, `v_t`, and per chain step `i` the target `v_{t+i+1} - v_{t+i}` and a
    /// mask (1 where graph step `t + i` exists, else 0 with target 0), each `[N]`.
    #[allow(clippy::type_complexity)]
    pub fn batch_chained(
        &self,
        samples: &[(usize, usize)],
        steps: usize,
    ) -> Result<(GraphBatch, Vec<f32>, Vec<Vec<f32>>, Vec<Vec<f32>>), ExecutorError> {
        let (gb, v, first) = self.batch(samples)?;
        let mut targets = vec![first];
        let mut masks = vec![vec![1.0f32; gb.num_states]];
        for i in 1..steps {
            let mut target = Vec::with_capacity(gb.num_states);
            let mut mask = Vec::with_capacity(gb.num_states);
            for &(g, t) in samples {
                let tr = &self.traces[g];
                let states = self.graphs[g].num_states();
                if t + i < tr.steps() {
                    let (now, next) = (tr.iterate(t + i), tr.iterate(t + i + 1));
                    target.extend(next.iter().zip(now).map(|(&b, &a)| (b - a) as f32));
                    mask.extend(std::iter::repeat_n(1.0f32, states));
                } else {
                    target.extend(std::iter::repeat_n(0.0f32, states));
                    mask.extend(std::iter::repeat_n(0.0f32, states));
                }
            }
            targets.push(target);
            masks.push(mask);
        }
        Ok((gb, v, targets, masks))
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

    #[test]
    fn chained_targets_are_the_following_vi_differences_masked_past_the_trace() {
        let mut rng = StdRng::seed_from_u64(0);
        let kind = GraphKind::Random(RandomDeterministic {
            num_states: 4,
            num_actions: 2,
        });
        let d = ViDataset::generate(&kind, 2, &ViConfig::default(), &mut rng).unwrap();
        let last = d.traces[0].steps() - 1;
        let (_, v, targets, masks) = d.batch_chained(&[(1, 0), (0, last)], 3).unwrap();
        let (_, v1, t1) = d.batch(&[(1, 0), (0, last)]).unwrap();
        assert_eq!((v, targets[0].clone()), (v1, t1));
        let tr = &d.traces[1];
        for i in 1..3 {
            // Graph 1 from t = 0: step i is v_{i+1} - v_i, unmasked.
            for s in 0..4 {
                let want = tr.iterate(i + 1)[s] - tr.iterate(i)[s];
                assert!((f64::from(targets[i][s]) - want).abs() < 1e-6);
                assert_eq!(masks[i][s], 1.0);
            }
            // Graph 0 from its last step: nothing follows, masked with target 0.
            assert!(targets[i][4..].iter().all(|&x| x == 0.0));
            assert!(masks[i][4..].iter().all(|&x| x == 0.0));
        }
        assert!(masks[0].iter().all(|&x| x == 1.0));
    }
}
