//! [`probe_wgpu`]: the one check that a wgpu adapter works, shared by the trainer's
//! backend choice (`--backend wgpu`) and the tests' wgpu helper (`xlvin-testkit`).
//!
//! Creating a wgpu device is lazy in burn: the first operation picks the adapter and
//! panics when there is none. The probe runs one tiny computation, turns that panic into an
//! error, and checks the result.

use burn::tensor::{Device, Tensor, TensorData};

/// A working wgpu device: `[1, 2] + 1` computed on it equals `[2, 3]`. The error says why
/// not (no adapter: the panic's message; a wrong result: what was computed).
pub fn probe_wgpu() -> Result<Device, String> {
    let probe = std::panic::catch_unwind(|| {
        let device = Device::wgpu(Default::default());
        let t = Tensor::<1>::from_data(TensorData::new(vec![1.0f32, 2.0], [2]), &device);
        let back = t.add_scalar(1.0).try_into_vec_as::<f32>();
        (device, back)
    });
    match probe {
        Ok((device, Ok(v))) if v == [2.0, 3.0] => Ok(device),
        Ok((_, Ok(v))) => Err(format!("the wgpu probe computed {v:?} instead of [2, 3]")),
        Ok((_, Err(e))) => Err(format!("{e:?}")),
        Err(panic) => Err(panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_else(|| "wgpu initialisation panicked".into())),
    }
}
