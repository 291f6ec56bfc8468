//! [`with_values`]: a parameter given host values, the one way the workspace's seeded
//! initialisers (PPO's orthogonal one, the encoders' uniform one, the planners' own) and
//! the tests set weights.

use burn::module::Param;
use burn::tensor::{Tensor, TensorData};

/// `param` with `values` (row-major, its own shape), on its device and with its gradient
/// requirement and id, without triggering burn's lazy initialisation of the old values.
///
/// # Panics
/// When `values` does not have the parameter's number of elements (a bug of the caller:
/// every caller computes the values from the parameter's own shape).
pub fn with_values<const D: usize>(param: Param<Tensor<D>>, values: Vec<f32>) -> Param<Tensor<D>> {
    let shape = param.lazy_shape();
    assert_eq!(
        values.len(),
        shape.num_elements(),
        "with_values: {} values for a parameter of shape {shape:?}",
        values.len()
    );
    let device = param.lazy_device();
    let id = param.id;
    param.transform_for_load(
        Tensor::from_data(TensorData::new(values, shape), &device),
        id,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::nn::LinearConfig;
    use burn::tensor::Device;

    #[test]
    fn the_values_replace_the_parameter_and_its_id_and_gradient_flag_stay() {
        let device = Device::flex().autodiff();
        let linear = LinearConfig::new(2, 3).init(&device);
        let id = linear.weight.id;
        let weight = with_values(linear.weight, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(weight.id, id);
        assert!(weight.val().is_require_grad());
        assert_eq!(
            weight.val().into_data().try_to_vec::<f32>().unwrap(),
            vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        );
    }
}
