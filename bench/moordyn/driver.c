/* Side-by-side driver (issue 18): runs MoorDyn v2 through its C API on the deck written by
 * write_deck.py, with the fairlead (coupled point 2, at rest at (350, 0, 0)) moved as our
 * bench/touchdown_500m.py moves end B: d(t) = r(t)·2 sin(2πt/10) in x and in z, with the
 * half-cosine ramp r = ½(1 − cos(πt/10)) for t < 10 s, 1 after (our dynamics.ramp_s, see
 * global-solver/src/solve/dynamics/excitation.rs). Statics = MoorDyn_Init (its catenary
 * and stationary initial-condition solvers), timed with the rest by the caller.
 *
 * MoorDyn moves a coupled point linearly over one coupling step from the position given at
 * its start with the velocity given; we give the secant velocity, so the point is exactly
 * on the prescribed path at every coupling instant. Coupling step DTC: default (0) dtM
 * itself, one MoorDyn step per MoorDyn_Step call; DTOUT must be a multiple of it.
 *
 * Usage: moordyn-driver DECK.txt OUT.csv [DURATION=60] [DTC=0 (dtM)] [DTOUT=0.1]
 * Writes OUT.csv: t_s,top_tension_n,mid_z_m (top tension: the top segment's tension incl.
 * internal damping, MoorDyn_GetLineFairTen; mid z: node N/2, arc length 250 m). Prints one
 * line: "dtM=<s> steps=<internal steps> init_s=<wall> dyn_s=<wall> status=ok|failed". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "MoorDyn2.h"

static const double PI = 3.14159265358979323846;

static void fairlead(double t, double x[3])
{
	const double ramp = t < 10.0 ? 0.5 * (1.0 - cos(PI * t / 10.0)) : 1.0;
	const double d = ramp * 2.0 * sin(2.0 * PI * t / 10.0);
	x[0] = 350.0 + d;
	x[1] = 0.0;
	x[2] = d;
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char** argv)
{
	if (argc < 3) {
		fprintf(stderr, "usage: %s DECK OUT.csv [DURATION] [DTC] [DTOUT]\n", argv[0]);
		return 2;
	}
	const double duration = argc > 3 ? atof(argv[3]) : 60.0;
	double dtc = argc > 4 ? atof(argv[4]) : 0.0;
	const double dtout = argc > 5 ? atof(argv[5]) : 0.1;
	FILE* out = fopen(argv[2], "w");
	if (!out) {
		perror(argv[2]);
		return 2;
	}
	const double t0 = now();
	MoorDyn md = MoorDyn_Create(argv[1]);
	if (!md)
		return 1;
	unsigned int ndof = 0, nseg = 0;
	MoorDyn_NCoupledDOF(md, &ndof);
	if (ndof != 3) {
		fprintf(stderr, "expected 3 coupled DOFs, got %u\n", ndof);
		return 1;
	}
	double x[3], x1[3], xd[3] = { 0, 0, 0 }, f[3];
	fairlead(0.0, x);
	if (MoorDyn_Init(md, x, xd) != MOORDYN_SUCCESS)
		return 1;
	const double t_init = now();
	MoorDynLine line = MoorDyn_GetLine(md, 1);
	MoorDyn_GetLineN(line, &nseg);
	double dtm = 0.0;
	MoorDyn_GetDt(md, &dtm);
	if (dtc <= 0.0)
		dtc = dtm;
	const long n_steps = lround(duration / dtc), out_every = lround(dtout / dtc);
	fprintf(out, "t_s,top_tension_n,mid_z_m\n");
	int status = 0;
	for (long k = 0; k <= n_steps; k++) {
		double t = k * dtc;
		if (k % out_every == 0) {
			double ten = 0.0, pos[3];
			MoorDyn_GetLineFairTen(line, &ten);
			MoorDyn_GetLineNodePos(line, nseg / 2, pos);
			fprintf(out, "%.6f,%.9g,%.9g\n", t, ten, pos[2]);
			if (!isfinite(ten) || !isfinite(pos[2])) {
				status = 1;
				break;
			}
		}
		if (k == n_steps)
			break;
		fairlead(t, x);
		fairlead(t + dtc, x1);
		for (int i = 0; i < 3; i++)
			xd[i] = (x1[i] - x[i]) / dtc;
		double dt = dtc;
		if (MoorDyn_Step(md, x, xd, f, &t, &dt) != MOORDYN_SUCCESS) {
			status = 1;
			break;
		}
	}
	const double t_end = now();
	MoorDyn_Close(md);
	fclose(out);
	printf("dtM=%.9g steps=%ld init_s=%.3f dyn_s=%.3f status=%s\n", dtm,
	       n_steps * (long)ceil(dtc / dtm - 1e-6), t_init - t0, t_end - t_init,
	       status ? "failed" : "ok");
	return status;
}
