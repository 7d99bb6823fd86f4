//! Unit tests of `geometry`: the polygon's queries and validation, and the
//! sweep against the all-pairs reference.
#![allow(clippy::unwrap_used)]

use super::*;

fn pt(x: f64, z: f64) -> Point {
    Point::new(x, z)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

fn close_pt(a: Point, b: Point) -> bool {
    close(a.x, b.x) && close(a.y, b.y)
}

fn unit_square() -> Polygon {
    Polygon::new(vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)]).unwrap()
}

/// Bar [-35, 10]..[35, 25] on a stem [-12.5, -25]..[12.5, 10], one CCW outline.
fn t_vertices() -> Vec<Point> {
    vec![
        pt(-12.5, -25.0),
        pt(12.5, -25.0),
        pt(12.5, 10.0),
        pt(35.0, 10.0),
        pt(35.0, 25.0),
        pt(-35.0, 25.0),
        pt(-35.0, 10.0),
        pt(-12.5, 10.0),
    ]
}

fn t_shape() -> Polygon {
    Polygon::new(t_vertices()).unwrap()
}

#[test]
fn square_basic_properties() {
    let sq = unit_square();
    assert_eq!(sq.edge_count(), 4);
    assert_eq!(sq.vertices().len(), 4);
    assert!(close(sq.signed_area(), 1.0));
    assert!(close_pt(sq.centroid(), pt(0.5, 0.5)));
    assert_eq!(sq.bounds(), (pt(0.0, 0.0), pt(1.0, 1.0)));
    assert_eq!(sq.edge(1), (pt(1.0, 0.0), pt(1.0, 1.0)));
    // Index wraps.
    assert_eq!(sq.edge(5), sq.edge(1));
    assert_eq!(sq.edge(3), (pt(0.0, 1.0), pt(0.0, 0.0)));
}

#[test]
fn t_area_and_centroid_match_hand_computation() {
    let t = t_shape();
    // Bar 70 x 15 centred at z = 17.5; stem 25 x 35 centred at z = -7.5.
    let (bar_area, bar_z) = (70.0 * 15.0, 17.5);
    let (stem_area, stem_z) = (25.0 * 35.0, -7.5);
    let area = bar_area + stem_area;
    let z = (bar_area * bar_z + stem_area * stem_z) / area;
    assert!(close(t.signed_area(), area), "area {}", t.signed_area());
    assert!(close_pt(t.centroid(), pt(0.0, z)), "centroid {:?}", t.centroid());
    // The vertex mean (z = 5) is a different point; make sure we did not
    // compute that instead.
    let mean_z = t_vertices().iter().map(|v| v.y).sum::<f64>() / 8.0;
    assert!(!close(t.centroid().y, mean_z));
}

#[test]
fn centroid_is_independent_of_offset_and_scale() {
    let shifted: Vec<Point> = t_vertices().iter().map(|v| v * 1e-3 + pt(1e4, -2e4)).collect();
    let t = Polygon::new(shifted).unwrap();
    let expected = t_shape().centroid() * 1e-3 + pt(1e4, -2e4);
    assert!((t.centroid() - expected).norm() < 1e-9);
    assert!((t.signed_area() - 1925.0e-6).abs() < 1e-12);
}

#[test]
fn t_contains_bar_stem_boundary_but_not_notch() {
    let t = t_shape();
    assert!(t.contains(pt(0.0, 20.0)), "bar centre");
    assert!(t.contains(pt(30.0, 20.0)), "bar right end");
    assert!(t.contains(pt(-30.0, 12.0)), "bar left end");
    assert!(t.contains(pt(0.0, -20.0)), "stem");
    assert!(!t.contains(pt(20.0, 0.0)), "right notch");
    assert!(!t.contains(pt(-20.0, 0.0)), "left notch");
    assert!(!t.contains(pt(0.0, 30.0)), "above");
    assert!(!t.contains(pt(40.0, 20.0)), "right of the bar");
    // Boundary: faces and corners, convex and concave.
    assert!(t.contains(pt(35.0, 15.0)));
    assert!(t.contains(pt(0.0, -25.0)));
    assert!(t.contains(pt(20.0, 10.0)));
    assert!(t.contains(pt(12.5, 10.0)));
    assert!(t.contains(pt(-35.0, 25.0)));
    // Rays from these run exactly along horizontal edges and through
    // their vertices, the classic trap for crossing tests.
    assert!(t.contains(pt(0.0, 10.0)));
    assert!(!t.contains(pt(-30.0, -25.0)));
    assert!(!t.contains(pt(30.0, -25.0)));
    assert!(!t.contains(pt(-30.0, 0.0)));
}

#[test]
fn contains_rejects_non_finite_points() {
    let t = t_shape();
    assert!(!t.contains(pt(f64::NAN, 0.0)));
    assert!(!t.contains(pt(0.0, f64::INFINITY)));
    assert!(t.distance_to_boundary(pt(f64::NAN, 0.0)).is_nan());
    let far = t.distance_to_boundary(pt(f64::NEG_INFINITY, 0.0));
    assert!(far.is_infinite() && far > 0.0);
}

#[test]
fn distance_to_boundary_inside_and_outside() {
    let t = t_shape();
    assert!(close(t.distance_to_boundary(pt(0.0, 17.5)), 7.5));
    assert!(close(t.distance_to_boundary(pt(0.0, -20.0)), 5.0));
    // In the notch the nearest boundary is the stem's side or the bar's underside.
    assert!(close(t.distance_to_boundary(pt(20.0, 0.0)), 7.5));
    assert!(close(t.distance_to_boundary(pt(35.0, 15.0)), 0.0));
    // Nearest to a corner, not to a line through an edge.
    assert!(close(t.distance_to_boundary(pt(38.0, 29.0)), 5.0));
}

#[test]
fn contains_disc_deep_in_bar_but_not_into_notch() {
    let t = t_shape();
    assert!(t.contains_disc(pt(0.0, 17.5), 7.0));
    assert!(!t.contains_disc(pt(0.0, 17.5), 8.0), "pokes out of the top");
    // Centre inside the bar, disc dips below z = 10 into the notch.
    let centre = pt(20.0, 12.0);
    assert!(t.contains(centre));
    assert!(!t.contains_disc(centre, 3.0));
    assert!(t.contains_disc(centre, 1.5));
    // A zero radius is plain containment.
    assert!(t.contains_disc(pt(35.0, 15.0), 0.0));
    assert!(!t.contains_disc(pt(20.0, 0.0), 0.0));
    // Centre outside: no radius makes the disc inside.
    assert!(!t.contains_disc(pt(20.0, 0.0), 1.0));
}

/// The room `disc_clearance` reports is exactly the slack a walk may use:
/// every disc whose centre is less than the room away is inside, and the
/// room is tight (a little further toward the nearest edge, it is not).
#[test]
fn disc_clearance_is_the_room_a_centre_may_move() {
    let t = t_shape();
    let r = 4.0;
    assert_eq!(
        t.disc_clearance(pt(0.0, 17.5), r).map(|c| close(c, 3.5)),
        Some(true)
    );
    assert_eq!(t.disc_clearance(pt(20.0, 0.0), r), None, "outside: no room");
    assert_eq!(t.disc_clearance(pt(0.0, 17.5), -1.0), None);
    let mut checked = 0;
    for i in 0..=70 {
        for j in 0..=50 {
            let c = pt(-35.0 + f64::from(i), -25.0 + f64::from(j));
            let Some(room) = t.disc_clearance(c, r) else {
                assert!(!t.contains_disc(c, r));
                continue;
            };
            assert!(t.contains_disc(c, r) && room >= 0.0);
            let near = t.distance_to_boundary(c);
            assert!(close(room, near - r), "{c:?}: room {room}, nearest edge {near}");
            for k in 0..16 {
                let a = f64::from(k) * std::f64::consts::TAU / 16.0;
                let q = c + Point::new(a.cos(), a.sin()) * (0.999 * room);
                assert!(t.contains_disc(q, r), "{q:?} within the room of {c:?}");
            }
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked} centres inside");
    // Tight: move a centre of the bar straight up past its room.
    let c = pt(0.0, 17.5);
    let room = t.disc_clearance(c, r).unwrap();
    assert!(!t.contains_disc(c + Point::new(0.0, room + 1e-6), r));
}

#[test]
fn contains_disc_refuses_bad_radius_and_centre() {
    let sq = unit_square();
    assert!(sq.contains_disc(pt(0.5, 0.5), 0.4));
    assert!(!sq.contains_disc(pt(0.5, 0.5), -0.1));
    assert!(!sq.contains_disc(pt(0.5, 0.5), f64::NAN));
    assert!(!sq.contains_disc(pt(0.5, 0.5), f64::INFINITY));
    assert!(!sq.contains_disc(pt(f64::NAN, 0.5), 0.1));
}

#[test]
fn clockwise_refused() {
    let mut v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)];
    v.reverse();
    assert_eq!(Polygon::new(v), Err(PolygonError::Clockwise));
    let mut t = t_vertices();
    t.reverse();
    assert_eq!(Polygon::new(t), Err(PolygonError::Clockwise));
}

#[test]
fn bow_tie_refused() {
    let v = vec![pt(0.0, 0.0), pt(1.0, 1.0), pt(1.0, 0.0), pt(0.0, 1.0)];
    assert_eq!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { edge_a: 0, edge_b: 2 })
    );
    // An unequal bow-tie has non-zero signed area, so only the
    // intersection test can catch it.
    let v = vec![pt(0.0, 0.0), pt(2.0, 2.0), pt(2.0, 0.0), pt(0.0, 1.0)];
    assert!(matches!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { .. })
    ));
}

#[test]
fn touching_and_folding_outlines_refused() {
    // Vertex 4 touches edge 0 from above.
    let v = vec![
        pt(0.0, 0.0),
        pt(4.0, 0.0),
        pt(4.0, 2.0),
        pt(3.0, 2.0),
        pt(2.0, 0.0),
        pt(1.0, 2.0),
        pt(0.0, 2.0),
    ];
    assert!(matches!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { .. })
    ));
    // Edge 2 runs back along edge 1.
    let v = vec![
        pt(0.0, 0.0),
        pt(2.0, 0.0),
        pt(2.0, 2.0),
        pt(2.0, 1.0),
        pt(0.0, 1.0),
    ];
    assert_eq!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { edge_a: 1, edge_b: 2 })
    );
}

#[test]
fn collinear_and_flat_refused() {
    let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(2.0, 0.0)];
    assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
    let v = vec![pt(0.0, 0.0), pt(1.0, 1.0), pt(3.0, 3.0), pt(2.0, 2.0)];
    assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
    // Not exactly collinear, but far too thin to be an object.
    let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(0.5, 1e-13)];
    assert_eq!(Polygon::new(v), Err(PolygonError::ZeroArea));
}

#[test]
fn non_finite_refused() {
    let v = vec![pt(0.0, 0.0), pt(1.0, f64::NAN), pt(1.0, 1.0)];
    assert_eq!(Polygon::new(v), Err(PolygonError::NonFinite { index: 1 }));
    let v = vec![pt(0.0, 0.0), pt(1.0, 0.0), pt(f64::INFINITY, 1.0)];
    assert_eq!(Polygon::new(v), Err(PolygonError::NonFinite { index: 2 }));
}

#[test]
fn repeated_vertex_refused() {
    let v = vec![
        pt(0.0, 0.0),
        pt(1.0, 0.0),
        pt(1.0, 1.0),
        pt(1.0, 1.0),
        pt(0.0, 1.0),
    ];
    assert_eq!(Polygon::new(v), Err(PolygonError::RepeatedVertex { index: 3 }));
    // Closing the ring explicitly.
    let v = vec![
        pt(0.0, 0.0),
        pt(1.0, 0.0),
        pt(1.0, 1.0),
        pt(0.0, 1.0),
        pt(0.0, 0.0),
    ];
    assert_eq!(Polygon::new(v), Err(PolygonError::RepeatedVertex { index: 0 }));
    let v = vec![pt(2.0, 2.0); 3];
    assert!(matches!(
        Polygon::new(v),
        Err(PolygonError::RepeatedVertex { .. })
    ));
}

#[test]
fn too_few_vertices_refused() {
    assert_eq!(
        Polygon::new(vec![pt(0.0, 0.0), pt(1.0, 0.0)]),
        Err(PolygonError::TooFewVertices { count: 2 })
    );
    assert_eq!(
        Polygon::new(Vec::new()),
        Err(PolygonError::TooFewVertices { count: 0 })
    );
}

#[test]
fn error_messages_read_well() {
    let msg = |e: PolygonError| e.to_string();
    assert_eq!(
        msg(PolygonError::TooFewVertices { count: 2 }),
        "needs at least 3 vertices, got 2"
    );
    assert_eq!(
        msg(PolygonError::NonFinite { index: 3 }),
        "vertex 3 is not finite"
    );
    assert_eq!(
        msg(PolygonError::RepeatedVertex { index: 4 }),
        "has vertex 4 equal to vertex 3 (consecutive vertices must differ)"
    );
    // Read after "the outline " in a scenario error.
    assert_eq!(
        msg(PolygonError::RepeatedVertex { index: 0 }),
        "ends by repeating vertex 0 (leave the closing vertex out: the edge back to vertex 0 is implied)"
    );
    assert_eq!(msg(PolygonError::ZeroArea), "has zero area");
    assert_eq!(
        msg(PolygonError::Clockwise),
        "is clockwise; list the vertices counter-clockwise"
    );
    assert_eq!(
        msg(PolygonError::SelfIntersecting { edge_a: 1, edge_b: 3 }),
        "edges 1 and 3 cross or touch (the outline must not self-intersect)"
    );
}

#[test]
fn edge_containing_segment_finds_faces() {
    let sq = unit_square();
    // Edge 3 runs from (0, 1) down to (0, 0): the left face.
    assert_eq!(
        sq.edge_containing_segment(pt(0.0, 0.2), pt(0.0, 0.8), 1e-9),
        Some(3)
    );
    // Slightly off the face but within tolerance, and reversed.
    assert_eq!(
        sq.edge_containing_segment(pt(1e-7, 0.8), pt(-1e-7, 0.2), 1e-6),
        Some(3)
    );
    // Reaching the corner still belongs to the left face alone.
    assert_eq!(
        sq.edge_containing_segment(pt(0.0, 0.0), pt(0.0, 0.5), 1e-9),
        Some(3)
    );
    assert_eq!(
        sq.edge_containing_segment(pt(0.2, 0.0), pt(0.9, 0.0), 1e-9),
        Some(0)
    );
    // Across the bottom-left corner: each end is on a different face.
    assert_eq!(sq.edge_containing_segment(pt(0.0, 0.5), pt(0.5, 0.0), 1e-6), None);
    // Running past the end of the face.
    assert_eq!(sq.edge_containing_segment(pt(0.0, 0.5), pt(0.0, 1.5), 1e-6), None);
    assert_eq!(
        sq.edge_containing_segment(pt(0.0, 0.2), pt(0.0, 0.8), f64::NAN),
        None
    );
}

#[test]
fn inward_normals_point_inside() {
    let sq = unit_square();
    assert!(close_pt(sq.inward_normal(0), pt(0.0, 1.0)));
    assert!(close_pt(sq.inward_normal(1), pt(-1.0, 0.0)));
    assert!(close_pt(sq.inward_normal(3), pt(1.0, 0.0)));
    let t = t_shape();
    for i in 0..t.edge_count() {
        let n = t.inward_normal(i);
        assert!(close(n.norm(), 1.0));
        let (a, b) = t.edge(i);
        let mid = (a + b) * 0.5;
        assert!(t.contains(mid + n * 0.5), "edge {i} inward");
        assert!(!t.contains(mid - n * 0.5), "edge {i} outward");
    }
}

#[test]
fn extreme_scales_do_not_panic() {
    let big: Vec<Point> = t_vertices().iter().map(|v| v * 1e300).collect();
    let t = Polygon::new(big).unwrap();
    assert!(t.signed_area() > 0.0);
    assert!(t.centroid().x.is_finite() && t.centroid().y.is_finite());
    assert!(close(t.inward_normal(0).norm(), 1.0));
    let _ = t.contains(pt(0.0, 1e301));
    let _ = t.contains_disc(pt(0.0, 1e301), 1e300);
    let _ = t.distance_to_boundary(pt(f64::MAX, -f64::MAX));

    let tiny: Vec<Point> = t_vertices().iter().map(|v| v * 1e-300).collect();
    assert_eq!(Polygon::new(tiny), Err(PolygonError::ZeroArea));
    let small: Vec<Point> = t_vertices().iter().map(|v| v * 1e-100).collect();
    let t = Polygon::new(small).unwrap();
    assert!(t.contains(pt(0.0, 20e-100)));
    assert!(!t.contains(pt(20e-100, 0.0)));
}

#[test]
fn radius_of_gyration_of_a_rectangle() {
    // J = A (w² + h²) / 12 about the centre.
    let r = Polygon::new(vec![
        Point::new(-40.0, -19.0),
        Point::new(40.0, -19.0),
        Point::new(40.0, 19.0),
        Point::new(-40.0, 19.0),
    ])
    .unwrap();
    let expect = ((80.0f64 * 80.0 + 38.0 * 38.0) / 12.0).sqrt();
    assert!((r.radius_of_gyration(Point::zeros()) - expect).abs() < 1e-9);
    // Parallel axes: J_p = J_c + A |p − c|².
    let off = (expect * expect + 25.0).sqrt();
    assert!((r.radius_of_gyration(Point::new(3.0, 4.0)) - off).abs() < 1e-9);
}

// ---- Big outlines: the collinear merge, the sweep, the cap ----

#[test]
fn collinear_vertices_are_merged_into_one_face() {
    // The unit square with its bottom face split twice and its left face
    // once (vertex 0 is itself in the middle of the left face).
    let v = vec![
        pt(0.0, 0.5),
        pt(0.0, 0.0),
        pt(0.25, 0.0),
        pt(0.75, 0.0),
        pt(1.0, 0.0),
        pt(1.0, 1.0),
        pt(0.0, 1.0),
    ];
    let p = Polygon::new(v).unwrap();
    assert_eq!(
        p.vertices(),
        &[pt(0.0, 0.0), pt(1.0, 0.0), pt(1.0, 1.0), pt(0.0, 1.0)]
    );
    assert_eq!(p, unit_square());
    // A segment across the old split points now lies on one face.
    assert_eq!(
        p.edge_containing_segment(pt(0.1, 0.0), pt(0.9, 0.0), 1e-9),
        Some(0)
    );
    // A sloped face split at a point on it, too.
    let v = vec![pt(0.0, 0.0), pt(3.0, 1.0), pt(6.0, 2.0), pt(0.0, 2.0)];
    assert_eq!(Polygon::new(v).unwrap().edge_count(), 3);
}

#[test]
fn fold_backs_are_not_merged_and_still_refused() {
    // The left face runs down to z = 0.2, back up to 0.6, then down again:
    // vertices 4 and 5 are on the line of their neighbours but not between
    // them. The all-pairs reference on the unmerged outline says (3, 4).
    let v = vec![
        pt(0.0, 0.0),
        pt(1.0, 0.0),
        pt(1.0, 1.0),
        pt(0.0, 1.0),
        pt(0.0, 0.2),
        pt(0.0, 0.6),
    ];
    assert_eq!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { edge_a: 3, edge_b: 4 })
    );
    // A spike out along the bottom face and straight back: vertex 1 is in
    // the middle of a straight run and merged, vertex 2 (the tip) is not.
    // The error still names the given edges the all-pairs test names.
    let v = vec![
        pt(0.0, 0.0),
        pt(2.0, 0.0),
        pt(3.0, 0.0),
        pt(2.5, 0.0),
        pt(2.5, 1.0),
        pt(0.0, 1.0),
    ];
    assert_eq!(reference::first_self_intersection(&v, 1e-12), Some((1, 2)));
    assert_eq!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { edge_a: 1, edge_b: 2 })
    );
}

#[test]
fn errors_name_the_given_vertices_after_a_merge() {
    // `touching_and_folding_outlines_refused`'s fold-back with edge 0 split
    // at (1, 0): the fold is now between given edges 2 and 3.
    let v = vec![
        pt(0.0, 0.0),
        pt(1.0, 0.0),
        pt(2.0, 0.0),
        pt(2.0, 2.0),
        pt(2.0, 1.0),
        pt(0.0, 1.0),
    ];
    let unit: Vec<Point> = v.clone();
    assert_eq!(
        reference::first_self_intersection(&unit, 1e-12),
        Some((2, 3)),
        "the reference on the unmerged outline"
    );
    assert_eq!(
        Polygon::new(v),
        Err(PolygonError::SelfIntersecting { edge_a: 2, edge_b: 3 })
    );
    // Repeated vertices are found before merging, so by their given index.
    let v = vec![
        pt(0.0, 0.0),
        pt(0.5, 0.0),
        pt(0.5, 0.0),
        pt(1.0, 0.0),
        pt(1.0, 1.0),
    ];
    assert_eq!(Polygon::new(v), Err(PolygonError::RepeatedVertex { index: 2 }));
}

#[test]
fn a_gentle_curve_is_not_collapsed_into_one_edge() {
    // 20 001 points on an arc of radius 10 from x = -1 to 1: each is within
    // 5e-10 of the chord through its neighbours, well inside the 1e-9 used
    // here, yet the arc bulges 0.05 from its end-to-end chord. Merging by the
    // local chord alone would flatten it; every dropped vertex must stay
    // within the tolerance of the edge that replaces it.
    let (r, tol) = (10.0f64, 1e-9);
    let count = 20_001;
    let mut v: Vec<Point> = (0..count)
        .map(|i| {
            let x = -1.0 + 2.0 * i as f64 / (count - 1) as f64;
            pt(x, r - (r * r - x * x).sqrt())
        })
        .collect();
    v.push(pt(1.0, 1.0));
    v.push(pt(-1.0, 1.0));
    let kept = merge::merge_collinear(&v, tol);
    assert!(kept.len() > 100, "only {} vertices kept", kept.len());
    assert!(kept.len() < count, "nothing merged");
    for w in kept.windows(2) {
        for dropped in (w[0] + 1)..w[1] {
            let d = point_segment_distance(v[dropped], v[w[0]], v[w[1]]);
            assert!(d <= tol * (1.0 + 1e-6), "vertex {dropped} is {d} from its edge");
        }
    }
}

#[test]
fn too_many_vertices_refused_with_the_cap() {
    let n = MAX_VERTICES + 1;
    let v: Vec<Point> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            pt(t.cos(), t.sin())
        })
        .collect();
    let e = Polygon::new(v).unwrap_err();
    assert_eq!(e, PolygonError::TooManyVertices { count: n });
    assert_eq!(
        e.to_string(),
        "has 100001 vertices; at most 100000 are accepted: simplify the outline"
    );
}

#[test]
fn a_fine_circle_loads() {
    // 50 000 vertices with a wobbling radius: nothing to merge, nothing
    // touching. A smoke test of the sweep (the all-pairs test took ~20 s for
    // this in debug), not a timing assertion.
    let n = 50_000;
    let v: Vec<Point> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = 1.0 + 0.01 * (7.0 * t).sin();
            pt(r * t.cos(), r * t.sin())
        })
        .collect();
    let p = Polygon::new(v).unwrap();
    assert_eq!(p.edge_count(), n);
    assert!(p.contains(pt(0.0, 0.0)));
}

mod sweep {
    //! The sweep must return exactly the all-pairs reference's pair.
    use super::super::intersect::first_self_intersection;
    use super::super::reference;
    use super::*;
    use proptest::prelude::*;

    fn agree(v: &[Point], tol: f64) -> Result<(), TestCaseError> {
        let sweep = first_self_intersection(v, tol);
        let all_pairs = reference::first_self_intersection(v, tol);
        prop_assert_eq!(sweep, all_pairs, "tol {} outline {:?}", tol, v);
        Ok(())
    }

    /// Any points: mostly tangled outlines with many crossings.
    fn tangled() -> impl Strategy<Value = Vec<Point>> {
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 3..40)
            .prop_map(|v| v.into_iter().map(|(x, z)| pt(x, z)).collect())
    }

    /// Points on a coarse grid: exact collinearity, shared points, edges
    /// that run along each other and touch at end points — the cases where
    /// the tolerance and the neighbour rules decide.
    fn on_a_grid() -> impl Strategy<Value = Vec<Point>> {
        prop::collection::vec((0i32..5, 0i32..5), 3..25).prop_map(|v| {
            v.into_iter()
                .map(|(x, z)| pt(f64::from(x), f64::from(z)))
                .collect()
        })
    }

    /// Star-shaped (simple) outlines, with one vertex possibly pulled onto
    /// the origin or out past its neighbours (the first touch or crossing
    /// can then be anywhere in the list).
    fn stars() -> impl Strategy<Value = Vec<Point>> {
        (
            prop::collection::vec(0.05f64..1.0, 3..60),
            any::<prop::sample::Index>(),
            prop::sample::select(vec![None, Some(0.0), Some(3.0), Some(-0.5)]),
        )
            .prop_map(|(radii, which, pull)| {
                let n = radii.len();
                let mut v: Vec<Point> = radii
                    .iter()
                    .enumerate()
                    .map(|(i, r)| {
                        let t = std::f64::consts::TAU * i as f64 / n as f64;
                        pt(r * t.cos(), r * t.sin())
                    })
                    .collect();
                if let Some(k) = pull {
                    let i = which.index(n);
                    v[i] *= k;
                }
                v
            })
    }

    /// Combs whose teeth run along either axis, with one tooth possibly
    /// stretched to touch its neighbour: many overlapping intervals on one
    /// axis, the sweep's worst case.
    fn combs() -> impl Strategy<Value = Vec<Point>> {
        (
            2usize..12,
            any::<bool>(),
            prop::option::of((0usize..12, 0.0f64..1.5)),
        )
            .prop_map(|(teeth, swap, stretch)| {
                let mut v = vec![pt(0.0, 0.0)];
                for k in 0..teeth {
                    let x = k as f64;
                    let len = match stretch {
                        Some((i, s)) if i == k => 1.0 + s,
                        _ => 1.0,
                    };
                    v.push(pt(x + 0.5, 0.0));
                    v.push(pt(x + 0.5, -len));
                    v.push(pt(x + 1.0, -len));
                    v.push(pt(x + 1.0, 0.0));
                }
                v.push(pt(teeth as f64 + 0.5, 1.0));
                v.push(pt(0.0, 1.0));
                if swap {
                    v.iter_mut().for_each(|p| *p = pt(p.y, p.x));
                }
                v
            })
    }

    /// `v` in the coordinates `Polygon::new` validates in, and its tolerance
    /// (the same expressions, so the same rounding).
    fn to_unit(v: &[Point]) -> (Vec<Point>, f64) {
        let (min, max) = bounding_box(v);
        let half = Point::new(max.x * 0.5 - min.x * 0.5, max.y * 0.5 - min.y * 0.5);
        let centre = Point::new(min.x * 0.5 + max.x * 0.5, min.y * 0.5 + max.y * 0.5);
        let scale = half.x.max(half.y);
        let unit = v.iter().map(|p| (p - centre) / scale).collect();
        (unit, REL_TOL * 2.0 * (half.x / scale).hypot(half.y / scale))
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

        /// Merging changes no verdict: where `Polygon::new` gets as far as
        /// the self-intersection test, it refuses exactly when the all-pairs
        /// test on the *unmerged* outline finds a pair. It names a pair of
        /// given edges that touch, and without merged vertices exactly the
        /// all-pairs test's pair.
        #[test]
        fn merging_keeps_the_verdict_and_names_given_edges(v in on_a_grid()) {
            let (unit, tol) = to_unit(&v);
            let old = reference::first_self_intersection(&unit, tol);
            match Polygon::new(v.clone()) {
                Err(PolygonError::SelfIntersecting { edge_a, edge_b }) => {
                    prop_assert!(old.is_some(), "outline {:?}", v);
                    prop_assert!(edge_a < edge_b && edges_touch(&unit, edge_a, edge_b, tol), "outline {:?}", v);
                    if merge::merge_collinear(&unit, tol).len() == v.len() {
                        prop_assert_eq!(old, Some((edge_a, edge_b)), "outline {:?}", v);
                    }
                }
                Ok(_) | Err(PolygonError::Clockwise) => prop_assert_eq!(old, None, "outline {:?}", v),
                // Checks before the merge (repeated vertices, all on a line),
                // or flat once merged.
                Err(_) => {}
            }
        }

        #[test]
        fn on_tangled_outlines(v in tangled(), tol in prop::sample::select(vec![0.0, 1e-12, 1e-3, 0.05])) {
            agree(&v, tol)?;
        }

        #[test]
        fn on_grid_outlines(v in on_a_grid(), tol in prop::sample::select(vec![0.0, 1e-12, 0.5])) {
            agree(&v, tol)?;
        }

        #[test]
        fn on_stars(v in stars(), tol in prop::sample::select(vec![0.0, 1e-12, 1e-2])) {
            agree(&v, tol)?;
        }

        #[test]
        fn on_combs(v in combs(), tol in prop::sample::select(vec![0.0, 1e-12, 0.5])) {
            agree(&v, tol)?;
        }
    }
}

#[test]
fn a_point_snaps_to_the_closest_boundary_point_and_its_edge() {
    // The unit square, counter-clockwise from the origin: edge 0 is the bottom.
    let sq = Polygon::new(vec![
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(1.0, 1.0),
        Point::new(0.0, 1.0),
    ])
    .unwrap();
    assert_eq!(
        sq.closest_on_boundary(Point::new(0.3, -2.0)),
        Some((0, Point::new(0.3, 0.0)))
    );
    assert_eq!(
        sq.closest_on_boundary(Point::new(0.9, 0.4)),
        Some((1, Point::new(1.0, 0.4)))
    );
    // Inside, the nearest edge too; at a corner the lower index.
    assert_eq!(
        sq.closest_on_boundary(Point::new(0.5, 0.8)),
        Some((2, Point::new(0.5, 1.0)))
    );
    assert_eq!(
        sq.closest_on_boundary(Point::new(2.0, -1.0)),
        Some((0, Point::new(1.0, 0.0)))
    );
    // Clamped to the edge's segment.
    assert_eq!(sq.closest_on_edge(0, Point::new(-3.0, 5.0)), Point::new(0.0, 0.0));
    assert_eq!(sq.closest_on_boundary(Point::new(f64::NAN, 0.0)), None);
}
