//! State encoders `z: S -> R^k`.
//!
//! - [`MlpEncoder`]: vector observations, `in -> 2H -> H -> k` with ReLU between layers and
//!   a linear output (the latent is not squashed).
//! - [`CnnEncoder`]: image-like observations (mazes, pixels). It takes the observation
//!   *flat*, `[b, C*H*W]` in channel-major order (how every [`Env`](xlvin_envs::Env) hands
//!   out observations), multiplies it by a constant `scale` (1/255 for Atari's 0..=255
//!   pixels, 1 elsewhere), reshapes it to `[b, C, H, W]`, applies the configured
//!   convolutions with ReLU, reads the feature map out ([`CnnReadout`]: flattened, or at
//!   the agent's and the goal's cells), optionally applies a hidden fully connected layer
//!   with ReLU, and projects linearly to `k`.
//! - [`Encoder`] / [`EncoderConfig`]: either of the two, chosen at run time.

use burn::nn::conv::{Conv2d, Conv2dConfig};
use burn::nn::{Linear, LinearConfig, PaddingConfig2d};
use burn::prelude::*;
use burn::tensor::activation::relu;
use burn::tensor::ops::PadMode;
use xlvin_seeds::{component, derive};

use crate::init::seeded;

/// Configuration of an [`MlpEncoder`].
#[derive(Config, Debug)]
pub struct MlpEncoderConfig {
    /// Observation dimension.
    pub input: usize,
    /// Hidden width `H`: the layers are `input -> 2H -> H -> latent`.
    pub hidden: usize,
    /// Latent size `k`.
    #[config(default = 50)]
    pub latent: usize,
    /// Seed of the initial weights (see [`crate::init::seeded`]).
    #[config(default = 0)]
    pub seed: u64,
}

impl MlpEncoderConfig {
    /// Builds the encoder on `device`.
    pub fn init(&self, device: &Device) -> MlpEncoder {
        let encoder = MlpEncoder {
            l1: LinearConfig::new(self.input, 2 * self.hidden).init(device),
            l2: LinearConfig::new(2 * self.hidden, self.hidden).init(device),
            l3: LinearConfig::new(self.hidden, self.latent).init(device),
        };
        seeded(encoder, self.seed)
    }
}

/// MLP encoder for vector observations: `Linear -> ReLU -> Linear -> ReLU -> Linear`.
#[derive(Module, Debug)]
pub struct MlpEncoder {
    l1: Linear,
    l2: Linear,
    l3: Linear,
}

impl MlpEncoder {
    /// Encodes a batch of observations.
    ///
    /// `obs`: `[b, input]` -> `[b, latent]`.
    pub fn forward(&self, obs: Tensor<2>) -> Tensor<2> {
        let x = relu(self.l1.forward(obs)); // [b, 2H]
        let x = relu(self.l2.forward(x)); // [b, H]
        self.l3.forward(x) // [b, k]
    }

    /// Observation dimension this encoder expects.
    pub fn input_dim(&self) -> usize {
        self.l1.weight.lazy_shape()[0]
    }

    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        self.l3.weight.lazy_shape()[1]
    }
}

/// Features of the maze encoder's fully connected layer (seed appendix F: "128 latent
/// features").
pub const MAZE_FEATURES: usize = 128;

/// Features of the Atari encoder's fully connected layer (the Nature DQN's and PytorchRL
/// `CNNBase`'s `hidden_size = 512`).
pub const ATARI_FEATURES: usize = 512;

/// One convolution of a [`CnnEncoder`] (square kernel, symmetric zero padding).
#[derive(Config, Debug)]
pub struct ConvLayerConfig {
    /// Output channels.
    pub channels: usize,
    /// Kernel size (square).
    pub kernel: usize,
    /// Stride.
    #[config(default = 1)]
    pub stride: usize,
    /// Zero padding on every side.
    #[config(default = 0)]
    pub padding: usize,
}

/// How a [`CnnEncoder`] turns its last feature map `[c, h, w]` into one vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CnnReadout {
    /// All of it, flattened: `c h w` features (the Nature DQN; the plainest reading of the
    /// paper's maze encoder, whose read-out the paper does not state). A fully connected
    /// layer over it has separate weights for every cell, so what it learns at one
    /// position does not carry to another.
    Flatten,
    /// Translation-invariant: the features at the agent's cell and at the goal's cell,
    /// and the goal's offset from the agent, `2 c + 2` features. The cells are those of
    /// two one-hot observation channels (each channel's values weight the cells, so a
    /// one-hot channel selects its cell); the offset is `(row, column)` of goal minus
    /// agent, divided by `h` and `w`. Needs convolutions that keep the input's spatial
    /// size. This project's ablation, not the paper's: VIN and GPPN read their value map
    /// at the agent's cell in the same way.
    AgentGoal {
        /// Observation channel marking the agent's cell.
        agent: usize,
        /// Observation channel marking the goal's cell.
        goal: usize,
    },
}

/// Configuration of a [`CnnEncoder`].
#[derive(Config, Debug)]
pub struct CnnEncoderConfig {
    /// Input channels `C`.
    pub in_channels: usize,
    /// Input height `H`.
    pub height: usize,
    /// Input width `W`.
    pub width: usize,
    /// The convolutions, in order (each followed by ReLU).
    pub layers: Vec<ConvLayerConfig>,
    /// Latent size `k` (output of the final linear layer).
    pub latent: usize,
    /// How the last feature map is read out.
    #[config(default = "CnnReadout::Flatten")]
    pub readout: CnnReadout,
    /// Width of a fully connected layer (with ReLU) between the read-out feature map and
    /// the latent; `None`: the read-out features are projected to `k` directly.
    #[config(default = "None")]
    pub hidden: Option<usize>,
    /// Every observation entry is multiplied by this before the first convolution (1/255
    /// on Atari, whose frames hold 0..=255 as PytorchRL's `CNNBase` divides them).
    #[config(default = 1.0)]
    pub scale: f64,
    /// Seed of the initial weights.
    #[config(default = 0)]
    pub seed: u64,
}

impl CnnEncoderConfig {
    /// The maze encoder: observation `3 x n x n` (walls, agent, goal), three 3x3
    /// convolutions of 32 channels with padding 1 (spatial size kept), a fully connected
    /// layer of [`MAZE_FEATURES`] = 128 features with ReLU, then a linear map to `latent`
    /// (the paper, seed appendix F: "a three-layer CNN computing 128 latent features and 10
    /// outputs"; 10 is the latent of the maze agent). The channel count is this crate's
    /// choice (the paper gives none).
    pub fn maze(n: usize, latent: usize) -> Self {
        let conv = || ConvLayerConfig::new(32, 3).with_padding(1);
        Self::new(3, n, n, vec![conv(), conv(), conv()], latent).with_hidden(Some(MAZE_FEATURES))
    }

    /// [`CnnEncoderConfig::maze`] with the [`CnnReadout::AgentGoal`] read-out on the maze
    /// observation's agent (1) and goal (2) channels: `2 x 32 + 2` features into the same
    /// 128-feature layer.
    pub fn maze_agent_goal(n: usize, latent: usize) -> Self {
        Self::maze(n, latent).with_readout(CnnReadout::AgentGoal { agent: 1, goal: 2 })
    }

    /// The DQN (Nature) pixel encoder for Atari as PytorchRL's `CNNBase` builds it: `4 x
    /// 84 x 84` stacked grey frames in 0..=255 scaled by 1/255, convolutions 32@8x8/4,
    /// 64@4x4/2, 64@3x3/1 (each with ReLU; feature map 64 x 7 x 7 = 3136), a fully
    /// connected layer of [`ATARI_FEATURES`] = 512 with ReLU, then a linear map to
    /// `latent` (XLVIN's latent `z`; `CNNBase` stops at the 512 features, which its heads
    /// read).
    pub fn atari(latent: usize) -> Self {
        Self::new(
            4,
            84,
            84,
            vec![
                ConvLayerConfig::new(32, 8).with_stride(4),
                ConvLayerConfig::new(64, 4).with_stride(2),
                ConvLayerConfig::new(64, 3),
            ],
            latent,
        )
        .with_hidden(Some(ATARI_FEATURES))
        .with_scale(1.0 / 255.0)
    }

    /// The number of features the read-out hands to the fully connected layers, or `None`
    /// when the layers do not fit ([`CnnEncoderConfig::output_shape`]) or the read-out
    /// does not fit them (an [`CnnReadout::AgentGoal`] channel outside the input, or
    /// convolutions that change the spatial size).
    pub fn readout_features(&self) -> Option<usize> {
        let [c, h, w] = self.output_shape()?;
        match self.readout {
            CnnReadout::Flatten => Some(c * h * w),
            CnnReadout::AgentGoal { agent, goal } => {
                let fits = agent < self.in_channels
                    && goal < self.in_channels
                    && [h, w] == [self.height, self.width];
                fits.then_some(2 * c + 2)
            }
        }
    }

    /// Spatial size and channels after the convolutions, or `None` when a layer does not
    /// fit its input (kernel larger than the padded input, zero stride, no layers).
    pub fn output_shape(&self) -> Option<[usize; 3]> {
        self.feature_shapes()?.last().copied()
    }

    /// `[channels, height, width]` of the input and of every convolution's output, in
    /// order (`layers.len() + 1` shapes), or `None` as for
    /// [`CnnEncoderConfig::output_shape`].
    pub fn feature_shapes(&self) -> Option<Vec<[usize; 3]>> {
        let (mut c, mut h, mut w) = (self.in_channels, self.height, self.width);
        if self.layers.is_empty() || c == 0 {
            return None;
        }
        let mut shapes = Vec::with_capacity(self.layers.len() + 1);
        shapes.push([c, h, w]);
        for layer in &self.layers {
            if layer.stride == 0 || layer.kernel == 0 || layer.channels == 0 {
                return None;
            }
            let (ph, pw) = (h + 2 * layer.padding, w + 2 * layer.padding);
            if ph < layer.kernel || pw < layer.kernel {
                return None;
            }
            h = (ph - layer.kernel) / layer.stride + 1;
            w = (pw - layer.kernel) / layer.stride + 1;
            c = layer.channels;
            shapes.push([c, h, w]);
        }
        Some(shapes)
    }

    /// Builds the encoder on `device`.
    ///
    /// # Panics
    /// If the layers or the read-out do not fit the input (see
    /// [`CnnEncoderConfig::readout_features`]); check with `readout_features` first to
    /// handle that as an error.
    pub fn init(&self, device: &Device) -> CnnEncoder {
        let features = self.readout_features().unwrap_or_else(|| {
            panic!(
                "CNN layers or read-out do not fit a {}x{}x{} input: {self:?}",
                self.in_channels, self.height, self.width
            )
        });
        let mut convs = Vec::with_capacity(self.layers.len());
        let mut channels = self.in_channels;
        for layer in &self.layers {
            let p = layer.padding;
            convs.push(
                Conv2dConfig::new([channels, layer.channels], [layer.kernel, layer.kernel])
                    .with_stride([layer.stride, layer.stride])
                    .with_padding(PaddingConfig2d::Explicit(p, p, p, p))
                    .init(device),
            );
            channels = layer.channels;
        }
        let fc = self
            .hidden
            .map(|width| LinearConfig::new(features, width).init(device));
        let encoder = CnnEncoder {
            convs,
            fc,
            head: LinearConfig::new(self.hidden.unwrap_or(features), self.latent).init(device),
            in_channels: self.in_channels,
            height: self.height,
            width: self.width,
            scale: self.scale as f32,
            agent_goal: match self.readout {
                CnnReadout::Flatten => None,
                CnnReadout::AgentGoal { agent, goal } => Some([agent, goal]),
            },
            coords: match self.readout {
                CnnReadout::Flatten => None,
                CnnReadout::AgentGoal { .. } => Some(cell_coords(self.height, self.width, device)),
            },
        };
        seeded(encoder, derive(self.seed, component::ENCODER_LAYERS))
    }
}

/// Convolutional encoder; see the module docs.
#[derive(Module, Debug)]
pub struct CnnEncoder {
    convs: Vec<Conv2d>,
    fc: Option<Linear>,
    head: Linear,
    in_channels: usize,
    height: usize,
    width: usize,
    scale: f32,
    /// The agent's and the goal's channels of a [`CnnReadout::AgentGoal`] read-out;
    /// `None`: flatten.
    agent_goal: Option<[usize; 2]>,
    /// With `agent_goal`, every input cell's `(row / H, column / W)`, `[H W, 2]`
    /// ([`cell_coords`]): a constant, built once; not in the record, so checkpoints saved
    /// before it was kept here load unchanged.
    coords: Option<Tensor<2>>,
}

/// `(row / h, column / w)` of every cell of an `h x w` map, row-major: `[h w, 2]`.
fn cell_coords(h: usize, w: usize, device: &Device) -> Tensor<2> {
    let mut coords = Vec::with_capacity(h * w * 2);
    for row in 0..h {
        for col in 0..w {
            coords.push(row as f32 / h as f32);
            coords.push(col as f32 / w as f32);
        }
    }
    Tensor::from_data(TensorData::new(coords, [h * w, 2]), device)
}

/// `(row, column)` of the goal minus the agent's, divided by `(H, W)`, from their marker
/// channels (`[b, 2, H*W]`) and the cells' coordinates `coords` (`[H*W, 2]`,
/// [`cell_coords`]): `[b, 2]`.
fn goal_offset(markers: Tensor<3>, coords: Tensor<2>) -> Tensor<2> {
    let [b, _, hw] = markers.dims();
    let goal_minus_agent: Tensor<2> =
        markers.clone().narrow(1, 1, 1).reshape([b, hw]) - markers.narrow(1, 0, 1).reshape([b, hw]); // [b, hw]
    goal_minus_agent.matmul(coords) // [b, 2]
}

impl CnnEncoder {
    /// Encodes a batch of flat image observations.
    ///
    /// `obs`: `[b, C*H*W]` (channel-major) -> `[b, latent]`.
    ///
    /// When every convolution has stride 1 (the maze encoder), they run as im2col and one
    /// matrix product each, channel-last (`conv_im2col`): Flex's direct convolution and
    /// its transposed-convolution backward cost ~5x more on the maze's 8x8 and 16x16 maps.
    /// Strided convolutions (the Atari encoder) run on Flex as the fused layers of
    /// `xlvin_kernels::conv` (the fully connected layer too), elsewhere as burn's
    /// `Conv2d::forward`.
    pub fn forward(&self, obs: Tensor<2>) -> Tensor<2> {
        let [b, _] = obs.dims();
        let readout = self.agent_goal.zip(self.coords.as_ref());
        let markers =
            readout.map(|(channels, coords)| (self.markers(obs.clone(), channels), coords));
        let x: Tensor<4> = obs.reshape([b, self.in_channels, self.height, self.width]);
        let (map, fused) = self.feature_map(x); // [b, c, h, w]
        let mut x = match markers {
            None => map.flatten(1, 3), // [b, c*h*w]
            Some((markers, coords)) => {
                let [_, c, h, w] = map.dims();
                let cells: Tensor<3> = map.reshape([b, c, h * w]).swap_dims(1, 2); // [b, hw, c]
                let at = markers.clone().matmul(cells).reshape([b, 2 * c]); // [b, 2c]
                let offset = goal_offset(markers, coords.clone()); // [b, 2]
                Tensor::cat(vec![at, offset], 1) // [b, 2c + 2]
            }
        };
        if let Some(fc) = &self.fc {
            let fused_fc = fused
                .then(|| xlvin_kernels::conv::linear_relu(fc, &x))
                .flatten();
            x = fused_fc.unwrap_or_else(|| relu(fc.forward(x))); // [b, hidden]
        }
        self.head.forward(x) // [b, k]
    }

    /// The convolutions with their ReLUs on the unscaled images: `[b, C, H, W]` ->
    /// `[b, c, h, w]`, and whether they ran as the fused layers of `xlvin_kernels::conv`
    /// (then the fully connected layer does too).
    fn feature_map(&self, x: Tensor<4>) -> (Tensor<4>, bool) {
        let scaled = |x: Tensor<4>| if self.scale == 1.0 { x } else { x * self.scale };
        if self.convs.iter().all(im2col_applies) {
            let mut y = scaled(x).permute([0, 2, 3, 1]); // [b, h, w, c]
            for conv in &self.convs {
                y = relu(conv_im2col(conv, y)); // [b, h_l, w_l, c_l]
            }
            (y.permute([0, 3, 1, 2]), false) // [b, c, h, w]
        } else if let Some(map) = self.fused_feature_map(&x) {
            (map, true)
        } else {
            let mut x = scaled(x);
            for conv in &self.convs {
                x = relu(conv.forward(x)); // [b, c_l, h_l, w_l]
            }
            (x, false)
        }
    }

    /// The strided convolutions (the Atari encoder) as fused layers on Flex, the scale
    /// folded into the first; `None` off Flex.
    fn fused_feature_map(&self, x: &Tensor<4>) -> Option<Tensor<4>> {
        xlvin_kernels::conv::conv_stack_relu(&self.convs, x, self.scale) // [b, c, h, w]
    }

    /// The agent's and the goal's marker channels of the (unscaled) flat observations:
    /// `[b, C*H*W]` -> `[b, 2, H*W]`, row 0 the agent's, row 1 the goal's.
    fn markers(&self, obs: Tensor<2>, [agent, goal]: [usize; 2]) -> Tensor<3> {
        let [b, _] = obs.dims();
        let planes: Tensor<3> = obs.reshape([b, self.in_channels, self.height * self.width]);
        Tensor::cat(
            vec![
                planes.clone().narrow(1, agent, 1),
                planes.narrow(1, goal, 1),
            ],
            1,
        )
    }

    /// Flat observation dimension `C*H*W` this encoder expects.
    pub fn input_dim(&self) -> usize {
        self.in_channels * self.height * self.width
    }

    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        self.head.weight.lazy_shape()[1]
    }
}

/// Whether [`conv_im2col`] computes `conv`: stride 1, no dilation, one group, square
/// kernel, explicit symmetric padding.
fn im2col_applies(conv: &Conv2d) -> bool {
    let [kh, kw] = conv.kernel_size;
    let symmetric = match conv.padding {
        PaddingConfig2d::Explicit(t, l, b, r) => t == l && l == b && b == r,
        PaddingConfig2d::Valid => true,
        _ => false,
    };
    conv.stride == [1, 1] && conv.dilation == [1, 1] && conv.groups == 1 && kh == kw && symmetric
}

/// `conv` (see [`im2col_applies`]) on a channel-last batch as im2col and one matrix
/// product: the `k^2` shifted windows of the zero-padded input side by side, times the
/// weight reordered to `[k^2 C_in, C_out]`.
///
/// The windows are gathered with one `select` of pixel rows (`[b ph pw, C_in]`, row index
/// [`im2col_rows`]), not as `k^2` slices and a concatenation: under autodiff each slice's
/// backward writes a zeroed copy of the whole input, and those copies took a third of the
/// maze agents' update time; the gather's backward is one scatter-add.
///
/// `x`: `[b, h, w, C_in]` -> `[b, h + 2p - k + 1, w + 2p - k + 1, C_out]`.
fn conv_im2col(conv: &Conv2d, x: Tensor<4>) -> Tensor<4> {
    let [k, _] = conv.kernel_size;
    let p = match conv.padding {
        PaddingConfig2d::Explicit(p, ..) => p,
        _ => 0,
    };
    let x = if p > 0 {
        x.pad([(p, p), (p, p), (0, 0)], PadMode::Constant(0.0)) // [b, h+2p, w+2p, c]
    } else {
        x
    };
    let [b, ph, pw, c] = x.dims();
    let (oh, ow) = (ph - k + 1, pw - k + 1);
    let rows = im2col_rows(b, ph, pw, k);
    let rows =
        Tensor::<1, Int>::from_data(TensorData::new(rows, [b * oh * ow * k * k]), &x.device());
    let pixels: Tensor<2> = x.reshape([b * ph * pw, c]);
    let cols: Tensor<2> = pixels.select(0, rows).reshape([b * oh * ow, k * k * c]);
    let [out, ..] = conv.weight.dims();
    // [out, c, k, k] -> [k, k, c, out]: row (i k + j) c + ch matches the windows' order.
    let weight: Tensor<2> = conv
        .weight
        .val()
        .permute([2, 3, 1, 0])
        .reshape([k * k * c, out]);
    let mut y = cols.matmul(weight); // [b oh ow, out]
    if let Some(bias) = &conv.bias {
        y = y + bias.val().unsqueeze_dim(0);
    }
    y.reshape([b, oh, ow, out])
}

/// The im2col row of every window pixel: for image `n`, output pixel `(y, x)` and kernel
/// offset `(i, j)` (in that order, `j` fastest), the row `n ph pw + (y + i) pw + x + j` of
/// the padded images flattened to `[b ph pw, C]`.
fn im2col_rows(b: usize, ph: usize, pw: usize, k: usize) -> Vec<i64> {
    let (oh, ow) = (ph - k + 1, pw - k + 1);
    let mut rows = Vec::with_capacity(b * oh * ow * k * k);
    for n in 0..b {
        for y in 0..oh {
            for x in 0..ow {
                for i in 0..k {
                    let start = n * ph * pw + (y + i) * pw + x;
                    rows.extend((start..start + k).map(|r| r as i64));
                }
            }
        }
    }
    rows
}

/// Configuration of an [`Encoder`]: an MLP or a CNN.
#[derive(Config, Debug)]
pub enum EncoderConfig {
    /// Vector observations.
    Mlp(MlpEncoderConfig),
    /// Image-like observations (maze grids, pixels).
    Cnn(CnnEncoderConfig),
}

impl EncoderConfig {
    /// Builds the encoder on `device`.
    pub fn init(&self, device: &Device) -> Encoder {
        match self {
            EncoderConfig::Mlp(c) => Encoder::Mlp(c.init(device)),
            EncoderConfig::Cnn(c) => Encoder::Cnn(c.init(device)),
        }
    }

    /// Flat observation dimension.
    pub fn input_dim(&self) -> usize {
        match self {
            EncoderConfig::Mlp(c) => c.input,
            EncoderConfig::Cnn(c) => c.in_channels * c.height * c.width,
        }
    }

    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        match self {
            EncoderConfig::Mlp(c) => c.latent,
            EncoderConfig::Cnn(c) => c.latent,
        }
    }

    /// The same configuration with another weight seed.
    pub fn with_seed(self, seed: u64) -> Self {
        match self {
            EncoderConfig::Mlp(c) => EncoderConfig::Mlp(c.with_seed(seed)),
            EncoderConfig::Cnn(c) => EncoderConfig::Cnn(c.with_seed(seed)),
        }
    }
}

/// An encoder `z`: [`MlpEncoder`] or [`CnnEncoder`].
// One encoder per model, built once: the size difference of the variants is irrelevant, and
// burn's `Module` derive does not see through a `Box`.
#[allow(clippy::large_enum_variant)]
#[derive(Module, Debug)]
pub enum Encoder {
    /// Vector observations.
    Mlp(MlpEncoder),
    /// Image-like observations.
    Cnn(CnnEncoder),
}

impl Encoder {
    /// Encodes a batch of flat observations: `[b, input]` -> `[b, latent]`.
    pub fn forward(&self, obs: Tensor<2>) -> Tensor<2> {
        match self {
            Encoder::Mlp(e) => e.forward(obs),
            Encoder::Cnn(e) => e.forward(obs),
        }
    }

    /// Flat observation dimension the encoder expects.
    pub fn input_dim(&self) -> usize {
        match self {
            Encoder::Mlp(e) => e.input_dim(),
            Encoder::Cnn(e) => e.input_dim(),
        }
    }

    /// Latent size `k`.
    pub fn latent(&self) -> usize {
        match self {
            Encoder::Mlp(e) => e.latent(),
            Encoder::Cnn(e) => e.latent(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mlp_maps_batch_to_latent() {
        let device = Device::flex();
        let enc = MlpEncoderConfig::new(4, 8).with_latent(5).init(&device);
        let out = enc.forward(Tensor::zeros([3, 4], &device));
        assert_eq!(out.dims(), [3, 5]);
        assert_eq!((enc.input_dim(), enc.latent()), (4, 5));
    }

    #[test]
    fn maze_cnn_keeps_spatial_size_then_128_features_then_the_latent() {
        let cfg = CnnEncoderConfig::maze(8, 10);
        assert_eq!(cfg.output_shape(), Some([32, 8, 8]));
        let device = Device::flex();
        let enc = cfg.init(&device);
        assert_eq!(
            enc.fc.as_ref().map(|fc| fc.weight.lazy_shape().dims::<2>()),
            Some([32 * 8 * 8, MAZE_FEATURES])
        );
        let out = enc.forward(Tensor::ones([2, 3 * 8 * 8], &device));
        assert_eq!(out.dims(), [2, 10]);
        assert_eq!(enc.input_dim(), 192);
    }

    #[test]
    fn im2col_convolutions_equal_burns_conv2d_forward_and_gradient() {
        use burn::tensor::Distribution;
        let device = Device::flex().autodiff();
        let cfg = CnnEncoderConfig::maze(5, 4).with_seed(3);
        let enc = cfg.init(&device);
        assert!(enc.convs.iter().all(im2col_applies));
        let obs: Tensor<2> = Tensor::random([3, 3 * 25], Distribution::Default, &device);
        let fast = enc.forward(obs.clone());
        // The same encoder through burn's convolution.
        let [b, _] = obs.dims();
        let mut x: Tensor<4> = obs.reshape([b, 3, 5, 5]);
        for conv in &enc.convs {
            x = relu(conv.forward(x));
        }
        let mut x: Tensor<2> = x.flatten(1, 3);
        if let Some(fc) = &enc.fc {
            x = relu(fc.forward(x));
        }
        let slow = enc.head.forward(x);
        let (f, s): (Vec<f32>, Vec<f32>) = (
            fast.clone().into_data().try_to_vec::<f32>().unwrap(),
            slow.clone().into_data().try_to_vec::<f32>().unwrap(),
        );
        for (a, b) in f.iter().zip(&s) {
            assert!((a - b).abs() < 1e-5, "{a} vs {b}");
        }
        let gf = fast.sum().backward();
        let gs = slow.sum().backward();
        let w = &enc.convs[0].weight;
        let (a, b): (Vec<f32>, Vec<f32>) = (
            w.grad(&gf)
                .unwrap()
                .into_data()
                .try_to_vec::<f32>()
                .unwrap(),
            w.grad(&gs)
                .unwrap()
                .into_data()
                .try_to_vec::<f32>()
                .unwrap(),
        );
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-4 * (1.0 + y.abs()), "{x} vs {y}");
        }
    }

    /// A flat maze-style observation (walls empty) of an `n x n` grid with the agent and
    /// the goal at the given cells.
    fn marked(n: usize, agent: (usize, usize), goal: (usize, usize)) -> Vec<f32> {
        let mut obs = vec![0.0f32; 3 * n * n];
        obs[n * n + agent.0 * n + agent.1] = 1.0;
        obs[2 * n * n + goal.0 * n + goal.1] = 1.0;
        obs
    }

    #[test]
    fn agent_goal_readout_is_the_feature_map_at_the_two_cells_and_the_offset() {
        let device = Device::flex();
        let n = 5;
        let cfg = CnnEncoderConfig::maze_agent_goal(n, 4).with_seed(7);
        assert_eq!(cfg.readout_features(), Some(2 * 32 + 2));
        let enc = cfg.init(&device);
        let mut obs = marked(n, (1, 3), (4, 0));
        for cell in [2, 7, 11, 20] {
            obs[cell] = 1.0; // walls
        }
        let obs: Tensor<2> = Tensor::from_data(TensorData::new(obs, [1, 3 * n * n]), &device);
        let got = enc.forward(obs.clone());
        // By hand: the conv features at (1, 3) and (4, 0), then the offset (3/5, -3/5).
        let (map, _) = enc.feature_map(obs.reshape([1, 3, n, n])); // [1, 32, n, n]
        let at = |r: usize, c: usize| -> Vec<f32> {
            xlvin_testkit::to_vec(map.clone().slice([0..1, 0..32, r..r + 1, c..c + 1]))
        };
        let mut features = at(1, 3);
        features.extend(at(4, 0));
        features.extend([3.0 / 5.0, -3.0 / 5.0]);
        let x: Tensor<2> = Tensor::from_data(TensorData::new(features, [1, 66]), &device);
        let want = enc.head.forward(relu(enc.fc.as_ref().unwrap().forward(x)));
        let (got, want) = (xlvin_testkit::to_vec(got), xlvin_testkit::to_vec(want));
        for (a, b) in got.iter().zip(&want) {
            assert!((a - b).abs() < 1e-5, "{a} vs {b}");
        }
    }

    #[test]
    fn agent_goal_readout_does_not_change_when_agent_and_goal_move_together_inside_the_maze() {
        // On an empty 10x10 maze, a 3-layer 3x3 stack sees 3 cells around each marker: away
        // from the border the read-out cannot tell the two placements apart; the flattened
        // read-out can.
        let device = Device::flex();
        let n = 10;
        let run = |cfg: CnnEncoderConfig, agent, goal| -> Vec<f32> {
            let obs = marked(n, agent, goal);
            xlvin_testkit::to_vec(cfg.init(&device).forward(Tensor::from_data(
                TensorData::new(obs, [1, 3 * n * n]),
                &device,
            )))
        };
        let shifted = |cfg: fn(usize, usize) -> CnnEncoderConfig| {
            let a = run(cfg(n, 6).with_seed(1), (3, 3), (4, 5));
            let b = run(cfg(n, 6).with_seed(1), (5, 4), (6, 6));
            a.iter()
                .zip(&b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f32::max)
        };
        assert!(shifted(CnnEncoderConfig::maze_agent_goal) < 1e-6);
        assert!(shifted(CnnEncoderConfig::maze) > 1e-4);
    }

    #[test]
    fn agent_goal_readout_that_does_not_fit_is_reported() {
        let outside =
            CnnEncoderConfig::maze(4, 8).with_readout(CnnReadout::AgentGoal { agent: 1, goal: 3 });
        assert_eq!(outside.readout_features(), None);
        let shrinking = CnnEncoderConfig::new(3, 4, 4, vec![ConvLayerConfig::new(2, 3)], 8)
            .with_readout(CnnReadout::AgentGoal { agent: 1, goal: 2 });
        assert_eq!(shrinking.output_shape(), Some([2, 2, 2]));
        assert_eq!(shrinking.readout_features(), None);
    }

    #[test]
    fn atari_cnn_has_dqn_feature_map() {
        assert_eq!(CnnEncoderConfig::atari(50).output_shape(), Some([64, 7, 7]));
    }

    #[test]
    fn scale_multiplies_the_observation_before_the_first_convolution() {
        // The same weights with scale 1/255 on pixels p and scale 1 on p / 255 agree.
        let device = Device::flex();
        let layers = || vec![ConvLayerConfig::new(2, 2).with_stride(2)];
        let scaled = CnnEncoderConfig::new(1, 4, 4, layers(), 3)
            .with_scale(1.0 / 255.0)
            .init(&device);
        let plain = CnnEncoderConfig::new(1, 4, 4, layers(), 3).init(&device);
        let pixels: Vec<f32> = (0..16).map(|i| (i * 17 % 256) as f32).collect();
        let unit: Vec<f32> = pixels.iter().map(|p| p / 255.0).collect();
        let run = |enc: &CnnEncoder, v: Vec<f32>| -> Vec<f32> {
            enc.forward(Tensor::from_data(TensorData::new(v, [1, 16]), &device))
                .into_data()
                .try_to_vec()
                .unwrap()
        };
        let (a, b) = (run(&scaled, pixels), run(&plain, unit));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-6, "{x} vs {y}");
        }
        assert_eq!(CnnEncoderConfig::atari(50).scale, 1.0 / 255.0);
        assert_eq!(CnnEncoderConfig::atari(50).hidden, Some(ATARI_FEATURES));
    }

    #[test]
    fn cnn_that_does_not_fit_is_reported() {
        let cfg = CnnEncoderConfig::new(1, 2, 2, vec![ConvLayerConfig::new(4, 3)], 8);
        assert_eq!(cfg.output_shape(), None);
        let no_layers = CnnEncoderConfig::new(1, 2, 2, vec![], 8);
        assert_eq!(no_layers.output_shape(), None);
    }

    #[test]
    fn cnn_reads_observations_channel_major() {
        // A 1x1 convolution of one channel on a 2-channel 1x2 image: the output must depend
        // on which flat entries belong to which channel. Compare with a hand computation.
        let device = Device::flex();
        let cfg = CnnEncoderConfig::new(2, 1, 2, vec![ConvLayerConfig::new(1, 1)], 1);
        let enc = cfg.init(&device);
        let w: Vec<f32> = enc.convs[0].weight.val().into_data().try_to_vec().unwrap(); // [1,2,1,1]
        let cb: f32 = enc.convs[0].bias.as_ref().unwrap().val().into_scalar();
        let hw: Vec<f32> = enc.head.weight.val().into_data().try_to_vec().unwrap(); // [2,1]
        let hb: f32 = enc.head.bias.as_ref().unwrap().val().into_scalar();
        // channel 0 = (1, 2), channel 1 = (3, 4)
        let obs = [1.0f32, 2.0, 3.0, 4.0];
        let pix = |i: usize| (w[0] * obs[i] + w[1] * obs[2 + i] + cb).max(0.0);
        let expected = hw[0] * pix(0) + hw[1] * pix(1) + hb;
        let got: f32 = enc
            .forward(Tensor::from_data(
                TensorData::new(obs.to_vec(), [1, 4]),
                &device,
            ))
            .into_scalar();
        assert!((got - expected).abs() < 1e-5, "{got} vs {expected}");
    }
}
