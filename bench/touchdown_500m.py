#!/usr/bin/env python3
"""Write the side-by-side benchmark model: the 500 m touchdown riser of issue 18.

L 500 m in 300 m of water, D 0.3 m, 150 kg/m, EA 5e8 N, EI 1e4 N·m², seabed 1e5 Pa/m
(normal_stiffness_n_per_m3), Cdn 1.2, Can 1.0; end A pinned on the seabed at the origin, end B
pinned at (350, 0, 0); top motion 2 m in x and in z at 10 s with a half-cosine ramp over the
first period; 60 s at dt 0.1 s, generalised-alpha. Usage:
    touchdown_500m.py ELEMENTS OUT.json [--dt S] [--duration S] [--bending linear|none]
"""
import argparse
import json

def model(elements, dt, duration):
    length = 500.0
    return {
        "title": f"Side-by-side benchmark: 500 m touchdown riser, {elements} elements, dt {dt} s",
        "environment": {
            "gravity_m_per_s2": 9.80665,
            "water_density_kg_per_m3": 1025.0,
            "water_depth_m": 300.0,
            "seabed": {"shape": {"kind": "flat"}, "normal_stiffness_n_per_m3": 1.0e5},
        },
        "line_types": [{
            "name": "touchdown riser",
            "mass_kg_per_m": 150.0,
            "outer_diameter_m": 0.3,
            "inner_diameter_m": 0.0,
            "contents_density_kg_per_m3": 0.0,
            "ea_n": 5.0e8,
            "gj_nm2": 1.0e4,
            "bending": {"linear": {"ei_nm2": 1.0e4}},
            "hydrodynamics": {"cd_normal": 1.2, "cd_axial": 0.0, "ca_normal": 1.0},
        }],
        "lines": [{
            "name": "riser",
            "end_a": {"position_m": [0.0, 0.0, -300.0], "condition": "pinned"},
            "end_b": {"position_m": [350.0, 0.0, 0.0], "condition": "pinned"},
            "sections": [{"line_type": "touchdown riser", "length_m": length,
                          "segment_length_m": length / elements}],
            "initial_shape": "catenary",
        }],
        "stages": [{"name": "weight and buoyancy", "increments": "auto"}],
        "dynamics": {
            "duration_s": duration,
            "time_step_s": dt,
            "scheme": "generalised_alpha",
            "rho_infinity": 0.4,
            "ramp_s": 10.0,
            "end_motions": [{"end": "B", "harmonic": [
                {"dof": "x", "amplitude_m": 2.0, "period_s": 10.0},
                {"dof": "z", "amplitude_m": 2.0, "period_s": 10.0},
            ]}],
            "channels": [
                {"quantity": "effective_tension_n", "arc_length_m": length},
                {"quantity": "z_m", "arc_length_m": 250.0},
            ],
        },
    }

def main():
    p = argparse.ArgumentParser()
    p.add_argument("elements", type=int)
    p.add_argument("out")
    p.add_argument("--dt", type=float, default=0.1)
    p.add_argument("--duration", type=float, default=60.0)
    a = p.parse_args()
    with open(a.out, "w") as f:
        json.dump(model(a.elements, a.dt, a.duration), f, indent=1)

if __name__ == "__main__":
    main()
