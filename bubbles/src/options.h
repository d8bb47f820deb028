/* bfbBubbles: command-line options. */
#ifndef BFB_OPTIONS_H
#define BFB_OPTIONS_H

#include <stdio.h>

#include "bubbles.h"
#include "times.h"

void bfb_usage(FILE *f);

/* Fills o and ts from argv (defaults for what is not given), then the gas of the
 * correlations: rho_g and mu_g from libbfbchem when -T0 and -feed are given (-rhog,
 * -mug override either), with their sources in o->rho_g_source / mu_g_source.
 * 0, or -1 with the message printed. -help prints the usage and exits. */
int bfb_options_parse(int argc, char **argv, bfb_options *o, bfb_time_sel *ts);

#endif
