/* Section-mean gas fraction over the bed height, Eq. (31) of the model paper, and the
 * bed expansion height by one of two rules:
 *   first: where the section mean first reaches a threshold (0.8 in the paper) going up;
 *   top:   the lowest height above which the section mean stays at or above the
 *          threshold.  A slug that spans a narrow column (or a wide gas layer under a
 *          lifted bed) stops the "first" scan at the slug; "top" finds the surface of
 *          the particles above it.  Both agree for a bed without such voids.
 *
 * The work is split so that a parallel caller can sum the per-bin totals over its
 * ranks between the two steps: accumulate on each rank, reduce, then evaluate. */
#ifndef BFB_BED_PROFILE_H
#define BFB_BED_PROFILE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum bfb_bed_status {
    BFB_BED_OK = 0,
    BFB_BED_NOT_REACHED = 1, /* the section mean never reaches the threshold */
    BFB_BED_BAD_INPUT = 2    /* n_bins < 1, height_max <= height_min, or NaN data */
};

/* One height section per cell row: round((height_max - height_min) / mean_cell_height),
 * clamped to [1, 100000]; mean_cell_height (m) is the mean over the cells of each cell's
 * extent along the upward direction (1 without a positive one). */
int bfb_bed_profile_rows(double height_min, double height_max, double mean_cell_height);

/* The height bin (0 .. n_bins-1) holding a cell centre at height (m) when the bins
 * split [height_min, height_max] evenly; -1 outside it or for a NaN height. */
long bfb_bed_profile_bin(double height, double height_min, double height_max, int n_bins);

/* Adds each cell's volume (m^3) and gas volume (m^3) to the height bin holding its
 * centre. height (m) is the cell centre along the upward direction; bins split
 * [height_min, height_max] evenly; cells outside it are left out (a gas layer
 * below a distributor must not dilute the lowest section). */
int bfb_bed_profile_accumulate(size_t n_cells, const double *height, const double *volume,
                               const double *gas_fraction, double height_min,
                               double height_max, int n_bins, double *bin_volume,
                               double *bin_gas_volume);

/* From the (reduced) per-bin totals: the section means (may be NULL) and the expansion
 * height (m), interpolated linearly between the centres of the bins where the mean
 * crosses the threshold.  Empty bins are skipped.  When the mean never reaches the
 * threshold the height is height_max and the status is BFB_BED_NOT_REACHED. */
int bfb_bed_expansion_height(int n_bins, double height_min, double height_max,
                             const double *bin_volume, const double *bin_gas_volume,
                             double threshold, double *section_mean, double *bed_height);

/* The "top" rule on the same totals: scanning down from the top, the crossing below the
 * highest section whose mean is under the threshold (interpolated like the above).
 * Every section at or above the threshold: height_min.  The highest non-empty section
 * under it: height_max and BFB_BED_NOT_REACHED. */
int bfb_bed_surface_from_top(int n_bins, double height_min, double height_max,
                             const double *bin_volume, const double *bin_gas_volume,
                             double threshold, double *bed_height);

#ifdef __cplusplus
}
#endif
#endif
