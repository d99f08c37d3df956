use super::*;

#[test]
fn the_section_frame_is_orthonormal_and_turns_with_the_tangent_by_the_smallest_rotation() {
    let t0 = Vec3::new(1.0, 0.4, -0.3).normalize();
    let [t, y, z] = turned_frame(&t0, &t0);
    // at the start: y₀ along e_z × t₀, z₀ = t₀ × y₀
    assert!((y - Vec3::z().cross(&t0).normalize()).norm() < 1e-15 && (z - t.cross(&y)).norm() < 1e-15);
    for now in [
        Vec3::new(0.2, 1.0, 0.5),
        Vec3::new(-0.9, 0.1, 0.3),
        Vec3::new(0.0, 0.0, 1.0),
    ] {
        let now = now.normalize();
        let [t, y, z] = turned_frame(&t0, &now);
        let frame = nalgebra::Matrix3::from_columns(&[t, y, z]);
        assert!((frame.transpose() * frame - nalgebra::Matrix3::identity()).norm() < 1e-14);
        assert!(frame.determinant() > 0.0);
        // the rotation about the axis t₀ × t by their angle takes the start frame to this one
        let axis = nalgebra::Unit::new_normalize(t0.cross(&now));
        let turn = nalgebra::Rotation3::from_axis_angle(&axis, t0.dot(&now).acos());
        let [_, y0, z0] = turned_frame(&t0, &t0);
        assert!(
            (turn * y0 - y).norm() < 1e-14 && (turn * z0 - z).norm() < 1e-14,
            "{now}"
        );
    }
    // in the x–y plane the frame is the planar one, (t, e_z × t, e_z)
    let (a, b) = (Vec3::new(0.8, 0.6, 0.0), Vec3::new(-0.6, 0.8, 0.0));
    let [t, y, z] = turned_frame(&a, &b);
    assert!((y - Vec3::z().cross(&t)).norm() < 1e-15 && (z - Vec3::z()).norm() < 1e-15);
    // a tangent along e_z starts with y₀ = e_y
    assert_eq!(turned_frame(&Vec3::z(), &Vec3::z())[1], Vec3::y());
}
