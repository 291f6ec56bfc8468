//! The differential test: the engine in its box2d-rs mode against `box2d_rs::B2world`
//! (`physics::Physics`, the same scene), bit for bit, over flights, contacts, crashes,
//! wind forces and time-of-impact events.

use super::super::physics::{Body as Which, Physics};
use super::*;

/// A terrain like Gymnasium's (heights drawn from a fixed LCG, helipad flattened).
fn terrain(seed: u64) -> ([f64; CHUNKS], [f64; CHUNKS]) {
    let mut x = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut h = [0.0; CHUNKS + 1];
    for v in h.iter_mut() {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *v = (x >> 11) as f64 / (1u64 << 53) as f64 * (VIEWPORT_H / SCALE / 2.0);
    }
    for v in &mut h[CHUNKS / 2 - 2..=CHUNKS / 2 + 2] {
        *v = VIEWPORT_H / SCALE / 4.0;
    }
    let mut cx = [0.0; CHUNKS];
    let mut sy = [0.0; CHUNKS];
    for i in 0..CHUNKS {
        cx[i] = VIEWPORT_W / SCALE / (CHUNKS as f64 - 1.0) * i as f64;
        let prev = if i == 0 { h[CHUNKS] } else { h[i - 1] };
        sy[i] = 0.33 * (prev + h[i] + h[i + 1]);
    }
    (cx, sy)
}

#[test]
fn engine_reproduces_box2d_rs_world_bit_for_bit() {
    // Random engine pulses, both worlds driven by the same impulses (computed from
    // each world's own lander state, so any divergence would feed back and grow).
    let mut steps_compared = 0;
    let mut touched_ground = 0;
    let mut toi_events = 0;
    for seed in 0..12u64 {
        let (cx, sy) = terrain(seed);
        let force = [
            (seed as f64 * 337.0) % 2000.0 - 1000.0,
            (seed as f64 * 711.0) % 2000.0 - 1000.0,
        ];
        let reference = Physics::new(-10.0, &cx, &sy, force);
        let mut engine = Engine::new(-10.0, &cx, &sy, force);
        engine.box2d_rs_compat();
        assert_eq!(reference.masses(), engine.masses());
        let mut x = seed + 99;
        for t in 0..600 {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let action = (x >> 60) % 4;
            let l = engine.body_state(Which::Lander);
            assert_eq!(
                reference.body_state(Which::Lander),
                l,
                "seed {seed} step {t}"
            );
            let angle = f64::from(l.angle);
            let (tip, side) = ((angle.sin(), angle.cos()), (-angle.cos(), angle.sin()));
            let d = [
                ((x >> 20) % 1000) as f64 / 30_000.0,
                ((x >> 30) % 1000) as f64 / 30_000.0,
            ];
            let pos = (f64::from(l.pos[0]), f64::from(l.pos[1]));
            if action == 2 {
                let ox = tip.0 * (4.0 / SCALE + 2.0 * d[0]) + side.0 * d[1];
                let oy = -tip.1 * (4.0 / SCALE + 2.0 * d[0]) - side.1 * d[1];
                let imp = [-ox * MAIN_ENGINE_POWER, -oy * MAIN_ENGINE_POWER];
                reference.apply_impulse(imp, [pos.0 + ox, pos.1 + oy]);
                engine.apply_impulse(imp, [pos.0 + ox, pos.1 + oy]);
            } else if action != 0 {
                let dir = action as f64 - 2.0;
                let ox = tip.0 * d[0] + side.0 * (3.0 * d[1] + dir * SIDE_ENGINE_AWAY / SCALE);
                let oy = -tip.1 * d[0] - side.1 * (3.0 * d[1] + dir * SIDE_ENGINE_AWAY / SCALE);
                let imp = [-ox * SIDE_ENGINE_POWER, -oy * SIDE_ENGINE_POWER];
                let p = [
                    pos.0 + ox - tip.0 * 17.0 / SCALE,
                    pos.1 + oy + tip.1 * SIDE_ENGINE_HEIGHT / SCALE,
                ];
                reference.apply_impulse(imp, p);
                engine.apply_impulse(imp, p);
            }
            if t % 7 == 3 {
                // Wind and turbulence go through these two.
                let (f, tq) = (
                    [((x >> 40) % 30) as f64 - 15.0, 0.0],
                    ((x >> 50) % 30) as f64 / 10.0 - 1.5,
                );
                reference.apply_force(f);
                engine.apply_force(f);
                reference.apply_torque(tq);
                engine.apply_torque(tq);
            }
            reference.step();
            engine.step();
            steps_compared += 1;
            for which in [Which::Lander, Which::Leg(0), Which::Leg(1)] {
                assert_eq!(
                    reference.body_state(which),
                    engine.body_state(which),
                    "seed {seed} step {t} {which:?}"
                );
            }
            for i in 0..2 {
                assert_eq!(
                    reference.joint_angle(i).to_bits(),
                    engine.joint_angle(i).to_bits()
                );
            }
            assert_eq!(
                reference.contacts(),
                engine.contacts(),
                "seed {seed} step {t}"
            );
            let c = engine.contacts();
            if c.leg_contact.iter().any(|&b| b) {
                touched_ground += 1;
            }
            if c.game_over || !engine.body_state(Which::Lander).awake || l.pos[0].abs() > 30.0 {
                break;
            }
        }
        toi_events += engine.core.toi_events;
    }
    assert!(steps_compared > 500, "{steps_compared}");
    assert!(toi_events > 0, "no time-of-impact event was compared");
    assert!(touched_ground > 0, "no episode reached the ground");
}
