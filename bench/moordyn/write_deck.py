#!/usr/bin/env python3
"""Write a MoorDyn v2 input deck for the side-by-side case of issue 18 (the 500 m touchdown
riser of bench/touchdown_500m.py), N segments. Usage:
    write_deck.py SEGMENTS OUT.txt [--dtm S | --dtm-factor F] [--cbot PA_S_PER_M]
        [--zeta Z] [--tscheme RK2]

Conversion from our model (all identical unless said):
- Diam 0.3 m (MoorDyn's volume-equivalent diameter: buoyancy, drag, added mass and seabed
  contact width, as our outer diameter), Mass/m 150 kg/m in air, EA 5e8 N, EI 1e4 N·m²,
  Cd 1.2 (normal), Ca 1.0 (normal), CdAx 0, CaAx 0.
- kBot 1e5 Pa/m: MoorDyn's seabed reaction is kBot·d·δ per metre of line (Line.cpp), δ the
  centreline's depth below the seabed: the same law as our normal_stiffness_n_per_m3
  (k·D·δ, centreline contact), so the number carries over unchanged.
- cBot (seabed damping, ours has none): default 10 % of the critical damping of the
  contact spring per metre, c = 0.1·2·sqrt(k·d·m_v)/d with m_v = m + ρ·Ca·A.
- BA/-zeta (internal axial damping, ours has none, MoorDyn's explicit scheme needs some):
  -zeta, default zeta 0.5 (MoorDyn: BA = zeta·l·sqrt(EA·m), l the segment).
- dtM: by default dtm-factor × l/c, c = sqrt(EA/m) the axial wave speed, l = L/N (the
  Courant rule; the factor found by trying, see bench/explicit-side-by-side.sh), rounded
  down to a whole fraction of the driver's output interval (0.1 s).
- WtrDpth 300, WtrDnsty 1025, g 9.80665; the anchor point Fixed at (0, 0, -300), the
  fairlead point Coupled at (350, 0, 0); initial condition: MoorDyn's default (catenary
  solver, then its stationary solver, TmaxIC 120 s, threshIC 0.001; --tmaxic/--threshic
  change them).
"""
import argparse
import math

L, D, M, EA, EI = 500.0, 0.3, 150.0, 5.0e8, 1.0e4
CD, CA, KBOT, RHO, G, DEPTH = 1.2, 1.0, 1.0e5, 1025.0, 9.80665, 300.0


def deck(n, dtm, cbot, zeta, tscheme, ic_options=""):
    return f"""--------------------- MoorDyn Input File ------------------------------------
Side-by-side benchmark (issue 18): 500 m touchdown riser, {n} segments
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
riser      {D}     {M}        {EA:.6e}   {-zeta}     {EI:.6e}   {CD}   {CA}   0.0     0.0
---------------------- POINTS --------------------------------
ID    Attachment  X       Y       Z       Mass   Volume  CdA    Ca
(#)   (-)         (m)     (m)     (m)     (kg)   (m^3)   (m^2)  (-)
1     Fixed       0.0     0.0     {-DEPTH}  0      0       0      0
2     Coupled     350.0   0.0     0.0     0      0       0      0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)     (#)      (#)      (m)       (-)      (-)
1    riser      1        2        {L}       {n}      -
---------------------- OPTIONS -----------------------------------------
{dtm:.9g}     dtM          time step of the mooring integration (s)
{tscheme}     tScheme      time integration scheme
{G}           g            gravity (m/s^2)
{RHO}         WtrDnsty     water density (kg/m^3)
{DEPTH}       WtrDpth      water depth (m)
{KBOT:.6e}    kBot         bottom stiffness (Pa/m)
{cbot:.6g}    cBot         bottom damping (Pa-s/m)
0             writeLog     no log file
1             disableOutput  no console progress nor output files
{ic_options}------------------------- need this line --------------------------------------
"""


def main():
    p = argparse.ArgumentParser()
    p.add_argument("segments", type=int)
    p.add_argument("out")
    p.add_argument("--dtm", type=float, help="MoorDyn time step, s (overrides the factor)")
    p.add_argument("--dtm-factor", type=float, default=1.0, help="dtM = factor * l / c")
    p.add_argument("--dtout", type=float, default=0.1, help="driver's output interval, s")
    p.add_argument("--cbot", type=float)
    p.add_argument("--zeta", type=float, default=0.5)
    p.add_argument("--tscheme", default="RK2")
    p.add_argument("--tmaxic", type=float, help="TmaxIC, s (MoorDyn's default 120)")
    p.add_argument("--threshic", type=float, help="threshIC (MoorDyn's default 0.001)")
    a = p.parse_args()
    area = math.pi * D * D / 4
    m_v = M + RHO * CA * area
    cbot = a.cbot if a.cbot is not None else 0.1 * 2 * math.sqrt(KBOT * D * m_v) / D
    dtm = a.dtm or a.dtm_factor * (L / a.segments) / math.sqrt(EA / M)
    # round down to a whole fraction of the output interval (the driver samples every 0.1 s)
    dtm = a.dtout / math.ceil(a.dtout / dtm - 1e-6)
    with open(a.out, "w") as f:
        ic = "".join(f"{v:g}     {k}\n" for k, v in (("TmaxIC", a.tmaxic), ("threshIC", a.threshic))
                     if v is not None)
        f.write(deck(a.segments, dtm, cbot, a.zeta, a.tscheme, ic))
    print(f"{dtm:.9g}")


if __name__ == "__main__":
    main()
