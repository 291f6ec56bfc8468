//! The same forward and backward pass on wgpu and on the CPU (Flex) agree within 1e-4.
//!
//! Runs on any wgpu adapter; CI uses Debian's software Vulkan (lavapipe:
//! `apt-get install -y libvulkan1 mesa-vulkan-drivers`), where the first run spends about
//! 90 s compiling shaders. If no wgpu adapter can be created at all the test prints a
//! notice and returns, unless `XLVIN_REQUIRE_WGPU` is set (as `.ci/run` does): then it
//! fails (`xlvin_testkit::wgpu_device`).

use burn::module::Module;
use burn::tensor::{Device, Distribution, Tensor, TensorData};
use rand::{SeedableRng, rngs::StdRng};
use xlvin_executor::{
    Aggregation, ExecutorModel, ExecutorModelConfig, GraphBatch, ProcessorConfig,
};
use xlvin_graph::{ErdosRenyi, Mdp, RandomDeterministic};

const TOL: f32 = 1e-4;

fn vals<const D: usize>(t: Tensor<D>) -> Vec<f32> {
    t.into_data().convert::<f32>().try_into_vec().unwrap()
}

fn close(what: &str, a: &[f32], b: &[f32]) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0f32, f32::max);
    assert!(worst <= TOL, "{what}: max |cpu - wgpu| = {worst:e}");
}

/// Loss, forward output and the gradients of every weight matrix.
fn fwd_bwd(
    model: &ExecutorModel,
    graphs: &[Mdp],
    v: &[f32],
    target: &[f32],
    device: &Device,
) -> Vec<(String, Vec<f32>)> {
    let refs: Vec<&Mdp> = graphs.iter().collect();
    let bt = GraphBatch::new(&refs, 0.9).unwrap().to_tensors(device);
    let n = v.len();
    let pred = model.forward(
        &bt,
        Tensor::from_data(TensorData::new(v.to_vec(), [n]), device),
    );
    let t = Tensor::<1>::from_data(TensorData::new(target.to_vec(), [n]), device);
    let loss = (pred.clone() - t).powi_scalar(2).mean();
    let grads = loss.backward();
    let g2 = |name: &str, p: &burn::module::Param<Tensor<2>>| {
        (name.to_string(), vals(p.val().grad(&grads).expect(name)))
    };
    vec![
        ("loss".into(), vals(loss)),
        ("prediction".into(), vals(pred)),
        g2("d encoder", &model.encoder.weight),
        g2("d sender", &model.processor.sender.weight),
        g2("d receiver", &model.processor.receiver.weight),
        g2("d edge", &model.processor.edge.weight),
        g2("d decoder", &model.decoder.weight),
    ]
}

#[test]
fn wgpu_forward_and_backward_agree_with_cpu() {
    let Some(gpu) = xlvin_testkit::wgpu_device("the executor wgpu agreement test") else {
        return;
    };
    let (cpu, gpu) = (Device::flex().autodiff(), gpu.autodiff());
    let mut rng = StdRng::seed_from_u64(5);
    for (aggregation, layer_norm, stochastic) in [
        (Aggregation::Max, true, true),
        (Aggregation::Sum, false, false),
    ] {
        let graphs: Vec<Mdp> = (0..3)
            .map(|_| {
                if stochastic {
                    ErdosRenyi {
                        num_states: 6,
                        num_actions: 3,
                        edge_prob: 0.4,
                        ..Default::default()
                    }
                    .generate(&mut rng)
                    .unwrap()
                } else {
                    RandomDeterministic {
                        num_states: 6,
                        num_actions: 3,
                    }
                    .generate(&mut rng)
                    .unwrap()
                }
            })
            .collect();
        let pc = ProcessorConfig {
            latent: 8,
            aggregation,
            layer_norm,
            ..Default::default()
        };
        let model_cpu = ExecutorModelConfig::new(pc)
            .with_decoder_hidden(4)
            .init(&cpu);
        let model_gpu = model_cpu.clone().fork(&gpu);
        let v: Vec<f32> = (0..18).map(|i| (i as f32 * 0.37).sin()).collect();
        let target: Vec<f32> = (0..18).map(|i| (i as f32 * 0.11).cos()).collect();
        let a = fwd_bwd(&model_cpu, &graphs, &v, &target, &cpu);
        let b = fwd_bwd(&model_gpu, &graphs, &v, &target, &gpu);
        for ((name, x), (_, y)) in a.iter().zip(&b) {
            close(&format!("{aggregation:?}/{name}"), x, y);
        }
    }
    // The agent's tree pass.
    let p = ProcessorConfig {
        latent: 8,
        ..Default::default()
    }
    .init(&Device::flex());
    let pg = p.clone().to_device(&gpu.clone());
    let x = Tensor::<3>::random([2, 15, 8], Distribution::Normal(0.0, 1.0), &Device::flex());
    let e = Tensor::<3>::ones([1, 14, 2], &Device::flex());
    let want = vals(p.run_tree(x.clone(), 2, 3, e.clone(), 3));
    let got = vals(pg.run_tree(x.to_device(&gpu), 2, 3, e.to_device(&gpu), 3));
    close("run_tree", &want, &got);
}
