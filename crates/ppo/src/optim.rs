//! Adam (PyTorch semantics) with global gradient-norm clipping.
//!
//! PPO clips the norm of *all* gradients together (`torch.nn.utils.clip_grad_norm_`), while
//! burn's `GradientClipping::Norm` clips each parameter's gradient on its own, so the
//! optimizer is written here: one pass over the module sums the squared gradients, a second
//! pass scales them by `min(1, max_norm / (norm + 1e-6))` and applies Adam,
//!
//! `m <- b1 m + (1 - b1) g`, `v <- b2 v + (1 - b2) g^2`,
//! `p <- p - lr * (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps)`,
//!
//! exactly `torch.optim.Adam` with a per-parameter step count `t`. All of it stays on the
//! device (no read-back). The moments are kept by [`ParamId`], which burnpack persists with
//! the weights, and are saved as JSON on the host, so a checkpoint written on one backend
//! resumes on any other.

use std::collections::HashMap;
use std::path::Path;

use burn::module::{Module, ModuleMapper, ModuleVisitor, Param, ParamId};
use burn::optim::GradientsParams;
use burn::tensor::{Device, Tensor, TensorData};
use serde::{Deserialize, Serialize};

use crate::error::PpoError;

/// Adam's hyperparameters (the learning rate is passed to each step).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AdamSettings {
    /// First-moment decay.
    pub beta1: f64,
    /// Second-moment decay.
    pub beta2: f64,
    /// Added to the denominator (PyTorch's `eps`; PPO implementations use 1e-5).
    pub eps: f64,
}

impl Default for AdamSettings {
    fn default() -> Self {
        Self {
            beta1: 0.9,
            beta2: 0.999,
            eps: 1e-8,
        }
    }
}

#[derive(Debug, Clone)]
struct Moments {
    step: u64,
    m: Tensor<1>, // [numel]
    v: Tensor<1>, // [numel]
}

/// Adam with optional global gradient-norm clipping, for any [`Module`].
#[derive(Debug, Clone)]
pub struct Adam {
    settings: AdamSettings,
    moments: HashMap<ParamId, Moments>,
}

#[derive(Serialize, Deserialize)]
struct SavedMoments {
    id: ParamId,
    step: u64,
    m: Vec<f32>,
    v: Vec<f32>,
}

#[derive(Serialize, Deserialize)]
struct SavedAdam {
    settings: AdamSettings,
    params: Vec<SavedMoments>,
}

impl Adam {
    /// A fresh optimizer (no moments yet).
    pub fn new(settings: AdamSettings) -> Self {
        Self {
            settings,
            moments: HashMap::new(),
        }
    }

    /// The hyperparameters.
    pub fn settings(&self) -> AdamSettings {
        self.settings
    }

    /// The global L2 norm of `grads` over the parameters of `module`, shape `[1]` (0 when
    /// there are no gradients).
    pub fn grad_norm<M: Module>(module: &M, grads: &GradientsParams) -> Option<Tensor<1>> {
        let mut visitor = SquaredNorm { grads, acc: None };
        module.visit(&mut visitor);
        visitor.acc.map(|s| s.sqrt())
    }

    /// One Adam step with learning rate `lr`. With `max_grad_norm = Some(c)` the gradients
    /// are first scaled so that their global norm is at most `c`. Returns the updated
    /// module and the global gradient norm before clipping (shape `[1]`, on the device).
    pub fn step<M: Module>(
        &mut self,
        lr: f64,
        module: M,
        mut grads: GradientsParams,
        max_grad_norm: Option<f32>,
    ) -> (M, Option<Tensor<1>>) {
        let norm = Self::grad_norm(&module, &grads);
        let scale = match (max_grad_norm, &norm) {
            (Some(max), Some(norm)) => Some(
                norm.clone()
                    .add_scalar(1e-6)
                    .recip()
                    .mul_scalar(max as f64)
                    .clamp_max(1.0),
            ),
            _ => None,
        };
        let mut mapper = AdamMapper {
            settings: self.settings,
            lr,
            scale,
            grads: &mut grads,
            moments: &mut self.moments,
        };
        let module = module.map(&mut mapper);
        (module, norm)
    }

    /// Writes the moments to `path` (JSON; reads them back from the device).
    pub fn save(&self, path: &Path) -> Result<(), PpoError> {
        let mut params = Vec::with_capacity(self.moments.len());
        let mut ids: Vec<&ParamId> = self.moments.keys().collect();
        ids.sort();
        for id in ids {
            let mo = &self.moments[id];
            let read = |t: &Tensor<1>| {
                t.clone()
                    .try_into_vec_as::<f32>()
                    .map_err(PpoError::readback("the Adam moments"))
            };
            params.push(SavedMoments {
                id: *id,
                step: mo.step,
                m: read(&mo.m)?,
                v: read(&mo.v)?,
            });
        }
        let saved = SavedAdam {
            settings: self.settings,
            params,
        };
        let text = serde_json::to_string(&saved)
            .map_err(PpoError::checkpoint_file("serialising", path))?;
        std::fs::write(path, text).map_err(PpoError::checkpoint_file("writing", path))
    }

    /// Reads moments written by [`Adam::save`], placing them on `device`.
    pub fn load(path: &Path, device: &Device) -> Result<Self, PpoError> {
        let text =
            std::fs::read_to_string(path).map_err(PpoError::checkpoint_file("reading", path))?;
        let saved: SavedAdam =
            serde_json::from_str(&text).map_err(PpoError::checkpoint_file("parsing", path))?;
        let device = device.clone().without_autodiff();
        let mut moments = HashMap::with_capacity(saved.params.len());
        for p in saved.params {
            if p.m.len() != p.v.len() {
                return Err(PpoError::Checkpoint {
                    path: path.display().to_string(),
                    message: format!("parameter {}: moments of unequal length", p.id),
                });
            }
            let n = p.m.len();
            let tensor = |x: Vec<f32>| Tensor::<1>::from_data(TensorData::new(x, [n]), &device);
            moments.insert(
                p.id,
                Moments {
                    step: p.step,
                    m: tensor(p.m),
                    v: tensor(p.v),
                },
            );
        }
        Ok(Self {
            settings: saved.settings,
            moments,
        })
    }
}

struct SquaredNorm<'a> {
    grads: &'a GradientsParams,
    acc: Option<Tensor<1>>,
}

impl ModuleVisitor for SquaredNorm<'_> {
    fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
        if let Some(g) = self.grads.get::<D>(param.id) {
            let s = g.square().sum(); // [1]
            self.acc = Some(match self.acc.take() {
                Some(acc) => acc + s,
                None => s,
            });
        }
    }
}

struct AdamMapper<'a> {
    settings: AdamSettings,
    lr: f64,
    scale: Option<Tensor<1>>,
    grads: &'a mut GradientsParams,
    moments: &'a mut HashMap<ParamId, Moments>,
}

impl ModuleMapper for AdamMapper<'_> {
    fn map_float<const D: usize>(&mut self, param: Param<Tensor<D>>) -> Param<Tensor<D>> {
        let (id, tensor, mapper) = param.consume();
        let Some(grad) = self.grads.remove::<D>(id) else {
            return Param::from_mapped_value(id, tensor, mapper);
        };
        let require_grad = tensor.is_require_grad();
        let was_autodiff = tensor.is_autodiff();
        let shape = tensor.shape();
        let n = shape.num_elements();
        let weights = tensor.inner(); // [..shape]
        let device = weights.device();
        let mut g = grad.reshape([n]); // [n]
        if let Some(scale) = &self.scale {
            g = g * scale.clone().to_device(&device);
        }
        let AdamSettings { beta1, beta2, eps } = self.settings;
        let (step, m, v) = match self.moments.remove(&id) {
            Some(mo) => (
                mo.step + 1,
                mo.m.to_device(&device).mul_scalar(beta1) + g.clone().mul_scalar(1.0 - beta1),
                mo.v.to_device(&device).mul_scalar(beta2) + g.square().mul_scalar(1.0 - beta2),
            ),
            None => (
                1,
                g.clone().mul_scalar(1.0 - beta1),
                g.square().mul_scalar(1.0 - beta2),
            ),
        };
        let bc1 = 1.0 - beta1.powi(step as i32);
        let bc2 = 1.0 - beta2.powi(step as i32);
        // lr * (m / bc1) / (sqrt(v / bc2) + eps)
        let denom = v.clone().div_scalar(bc2).sqrt().add_scalar(eps);
        let delta = m.clone().mul_scalar(self.lr / bc1) / denom; // [n]
        self.moments.insert(id, Moments { step, m, v });
        let updated = weights - delta.reshape(shape);
        let mut updated = if was_autodiff {
            updated.autodiff()
        } else {
            updated
        };
        if was_autodiff && require_grad {
            updated = updated.require_grad();
        }
        Param::from_mapped_value(id, updated, mapper)
    }
}
