#!/usr/bin/env python3
"""Write the side-by-side benchmark model: the 500 m touchdown riser of issue 18.

L 500 m in 300 m of water, D 0.3 m, 150 kg/m, EA 5e8 N, EI 1e4 N·m², seabed 1e5 Pa/m
(normal_stiffness_n_per_m3), Cdn 1.2, Can 1.0; end A pinned on the seabed at the origin, end B
pinned at (350, 0, 0); top motion 2 m in x and in z at 10 s with a half-cosine ramp over the
first period; 60 s at dt 0.1 s, generalised-alpha. `--bending hysteretic` replaces the linear
EI by the hysteretic Iwan/Masing law of the shipped seed 7-inch bending table
(data/tables/seed-7in.json, 10 MPa bore family, interpolated in tension; stick EI 2.5e6 N·m²,
slip EI 6.1e4 N·m²), for the issue's hysteretic cost target. Usage:
    touchdown_500m.py ELEMENTS OUT.json [--dt S] [--duration S] [--bending linear|hysteretic]
"""
import argparse
import json
import os

SEED_TABLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "tables",
                          "seed-7in.json")

def bending_law(kind):
    """The line type's `bending` object: linear EI 1e4 N·m², or the seed table, hysteretic."""
    if kind == "linear":
        return {"linear": {"ei_nm2": 1.0e4}}
    return {"table": {"file": os.path.normpath(SEED_TABLE), "mode": "hysteretic",
                      "internal_pressure_pa": 1.0e7}}

def model(elements, dt, duration, bending="linear"):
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
            "bending": bending_law(bending),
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
    p.add_argument("--bending", choices=["linear", "hysteretic"], default="linear")
    a = p.parse_args()
    with open(a.out, "w") as f:
        json.dump(model(a.elements, a.dt, a.duration, a.bending), f, indent=1)

if __name__ == "__main__":
    main()
