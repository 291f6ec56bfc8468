//! Deterministic weight initialisation on the host.
//!
//! Weights are drawn with a seeded [`rand`] generator in plain Rust and only then uploaded,
//! so the same seed gives bit-identical initial weights on Flex, NdArray and wgpu (burn's
//! own initialisers draw from each backend's generator, which differ and are seeded
//! globally). [`orthogonal`] follows `torch.nn.init.orthogonal_`, which CleanRL's PPO uses:
//! QR-decompose a Gaussian matrix and fix the signs so that `R` has a positive diagonal.

use burn::module::{Module, ModuleMapper, Param};
use burn::nn::Linear;
use burn::tensor::{Device, Tensor, TensorData};
use rand::Rng;
use rand_distr::StandardNormal;

/// A `rows x cols` matrix (row-major) with orthonormal rows (if `rows <= cols`) or
/// orthonormal columns (otherwise), scaled by `gain`, as `torch.nn.init.orthogonal_`
/// produces for a weight of shape `[rows, cols]`.
pub fn orthogonal<R: Rng + ?Sized>(rows: usize, cols: usize, gain: f64, rng: &mut R) -> Vec<f32> {
    // Work on a tall matrix a: n x m with n >= m; its orthonormal columns are the result
    // (transposed back when the requested matrix is wide).
    let (n, m) = if rows >= cols {
        (rows, cols)
    } else {
        (cols, rows)
    };
    // Column-major columns of the tall Gaussian matrix.
    let mut q: Vec<Vec<f64>> = (0..m)
        .map(|_| {
            (0..n)
                .map(|_| rng.sample::<f64, _>(StandardNormal))
                .collect()
        })
        .collect();
    // Modified Gram-Schmidt: q_j <- (a_j - sum_{i<j} <q_i, a_j> q_i) / r_jj with r_jj > 0,
    // which is the QR decomposition with a positive diagonal of R (torch's sign fix).
    for j in 0..m {
        for i in 0..j {
            let (done, rest) = q.split_at_mut(j);
            let qi = &done[i];
            let qj = &mut rest[0];
            let dot: f64 = qi.iter().zip(qj.iter()).map(|(a, b)| a * b).sum();
            for (x, y) in qj.iter_mut().zip(qi) {
                *x -= dot * y;
            }
        }
        let norm = q[j].iter().map(|x| x * x).sum::<f64>().sqrt();
        let norm = if norm > 0.0 { norm } else { 1.0 };
        for x in &mut q[j] {
            *x /= norm;
        }
    }
    let mut out = vec![0.0f32; rows * cols];
    for r in 0..rows {
        for c in 0..cols {
            // Tall: element (r, c) is column c, row r. Wide: it is the transpose.
            let v = if rows >= cols { q[c][r] } else { q[r][c] };
            out[r * cols + c] = (gain * v) as f32;
        }
    }
    out
}

/// A burn [`Linear`] layer `d_input -> d_output` with an orthogonal weight of gain `gain`
/// (torch's orientation `[d_output, d_input]`, stored transposed as burn's
/// `[d_input, d_output]`) and a constant bias.
pub fn orthogonal_linear<R: Rng + ?Sized>(
    d_input: usize,
    d_output: usize,
    gain: f64,
    bias: f32,
    rng: &mut R,
    device: &Device,
) -> Linear {
    let torch_w = orthogonal(d_output, d_input, gain, rng);
    let mut w = vec![0.0f32; d_input * d_output];
    for o in 0..d_output {
        for i in 0..d_input {
            w[i * d_output + o] = torch_w[o * d_input + i];
        }
    }
    let weight = Tensor::<2>::from_data(TensorData::new(w, [d_input, d_output]), device);
    let bias = Tensor::<1>::from_data(TensorData::new(vec![bias; d_output], [d_output]), device);
    Linear {
        weight: Param::from_tensor(weight),
        bias: Some(Param::from_tensor(bias)),
    }
}

/// `module` with every `weight` parameter re-drawn orthogonally with `gain` from `rng`, in
/// the module's field order, and every `bias` set to zero: PytorchRL's
/// `init(m, nn.init.orthogonal_, lambda x: nn.init.constant_(x, 0), gain)` applied to each
/// layer. A weight is orthogonal in torch's shape: `[out, in]` for a [`Linear`] (burn stores
/// it transposed, `[in, out]`), `[out, in * kh * kw]` for a convolution
/// `[out, in, kh, kw]`. Other parameters (LayerNorm's) are left as they are.
pub fn orthogonal_module<M: Module, R: Rng + ?Sized>(module: M, gain: f64, rng: &mut R) -> M {
    let mut mapper = OrthogonalInit {
        rng,
        gain,
        path: Vec::new(),
    };
    module.map(&mut mapper)
}

struct OrthogonalInit<'a, R: Rng + ?Sized> {
    rng: &'a mut R,
    gain: f64,
    path: Vec<String>,
}

impl<R: Rng + ?Sized> ModuleMapper for OrthogonalInit<'_, R> {
    fn enter_module(&mut self, name: &str, _container_type: &str) {
        self.path.push(name.to_string());
    }

    fn exit_module(&mut self, _name: &str, _container_type: &str) {
        self.path.pop();
    }

    fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let name = self.path.last().map(String::as_str).unwrap_or("");
        let shape = param.lazy_shape();
        let values = match (name, D) {
            ("weight", 2) => {
                // burn's [in, out] from torch's [out, in].
                let (d_in, d_out) = (shape[0], shape[1]);
                let torch_w = orthogonal(d_out, d_in, self.gain, self.rng);
                let mut w = vec![0.0f32; d_in * d_out];
                for o in 0..d_out {
                    for i in 0..d_in {
                        w[i * d_out + o] = torch_w[o * d_in + i];
                    }
                }
                w
            }
            ("weight", d) if d > 2 => {
                orthogonal(shape[0], shape[1..].iter().product(), self.gain, self.rng)
            }
            ("bias", 1) => vec![0.0; shape.num_elements()],
            _ => return param,
        };
        xlvin_kernels::param::with_values(param, values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand::rngs::StdRng;

    fn gram(m: &[f32], rows: usize, cols: usize, by_rows: bool) -> Vec<f64> {
        let k = if by_rows { rows } else { cols };
        let mut g = vec![0.0; k * k];
        for a in 0..k {
            for b in 0..k {
                let mut s = 0.0;
                if by_rows {
                    for c in 0..cols {
                        s += m[a * cols + c] as f64 * m[b * cols + c] as f64;
                    }
                } else {
                    for r in 0..rows {
                        s += m[r * cols + a] as f64 * m[r * cols + b] as f64;
                    }
                }
                g[a * k + b] = s;
            }
        }
        g
    }

    #[test]
    fn wide_orthogonal_has_orthonormal_rows_times_gain() {
        let mut rng = StdRng::seed_from_u64(3);
        let gain = 2f64.sqrt();
        let m = orthogonal(4, 64, gain, &mut rng);
        let g = gram(&m, 4, 64, true);
        for a in 0..4 {
            for b in 0..4 {
                let want = if a == b { gain * gain } else { 0.0 };
                assert!(
                    (g[a * 4 + b] - want).abs() < 1e-5,
                    "{a},{b}: {}",
                    g[a * 4 + b]
                );
            }
        }
    }

    #[test]
    fn tall_orthogonal_has_orthonormal_columns() {
        let mut rng = StdRng::seed_from_u64(4);
        let m = orthogonal(64, 2, 0.01, &mut rng);
        let g = gram(&m, 64, 2, false);
        assert!((g[0] - 1e-4).abs() < 1e-9 && (g[3] - 1e-4).abs() < 1e-9);
        assert!(g[1].abs() < 1e-9);
    }

    #[test]
    fn orthogonal_module_draws_a_convolution_and_a_linear_layer_as_torch_orients_them() {
        use burn::nn::LinearConfig;
        use burn::nn::conv::Conv2dConfig;
        #[derive(Module, Debug)]
        struct Two {
            conv: burn::nn::conv::Conv2d,
            fc: Linear,
        }
        let device = Device::flex();
        let two = Two {
            conv: Conv2dConfig::new([2, 3], [2, 2]).init(&device),
            fc: LinearConfig::new(5, 4).init(&device),
        };
        let gain = 2f64.sqrt();
        let two = orthogonal_module(two, gain, &mut StdRng::seed_from_u64(1));
        // The same generator, by hand: the conv's [3, 2*2*2] first, then the fc's [4, 5].
        let mut rng = StdRng::seed_from_u64(1);
        let conv = orthogonal(3, 8, gain, &mut rng);
        let fc = orthogonal(4, 5, gain, &mut rng);
        let got: Vec<f32> = two.conv.weight.val().into_data().try_to_vec().unwrap();
        assert_eq!(got, conv);
        let got: Vec<f32> = two.fc.weight.val().into_data().try_to_vec().unwrap(); // [5, 4]
        for o in 0..4 {
            for i in 0..5 {
                assert_eq!(got[i * 4 + o], fc[o * 5 + i]);
            }
        }
        let biases: Vec<f32> = two
            .conv
            .bias
            .unwrap()
            .val()
            .into_data()
            .try_to_vec()
            .unwrap();
        assert!(biases.iter().all(|b| *b == 0.0));
        // Rows of the conv weight are orthonormal times the gain.
        let g = gram(&conv, 3, 8, true);
        assert!((g[0] - 2.0).abs() < 1e-5 && g[1].abs() < 1e-5);
    }

    #[test]
    fn same_seed_same_weights() {
        let a = orthogonal(8, 5, 1.0, &mut StdRng::seed_from_u64(9));
        let b = orthogonal(8, 5, 1.0, &mut StdRng::seed_from_u64(9));
        let c = orthogonal(8, 5, 1.0, &mut StdRng::seed_from_u64(10));
        assert_eq!(a, b);
        assert_ne!(a, c);
    }
}
