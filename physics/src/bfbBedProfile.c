#include "bfbBedProfile.h"

#include <math.h>

int bfb_bed_profile_rows(double height_min, double height_max, double mean_cell_height)
{
    if (!(mean_cell_height > 0.0) || !(height_max > height_min)) return 1;
    const double rows = floor((height_max - height_min) / mean_cell_height + 0.5);
    return rows < 1.0 ? 1 : (rows > 100000.0 ? 100000 : (int)rows);
}

long bfb_bed_profile_bin(double height, double height_min, double height_max, int n_bins)
{
    if (n_bins < 1 || !(height_max > height_min) || !(height >= height_min && height <= height_max))
        return -1;
    long bin = (long)floor((height - height_min) * (n_bins / (height_max - height_min)));
    return bin >= n_bins ? n_bins - 1 : bin; /* a centre exactly on height_max */
}

int bfb_bed_profile_accumulate(size_t n_cells, const double *height, const double *volume,
                               const double *gas_fraction, double height_min,
                               double height_max, int n_bins, double *bin_volume,
                               double *bin_gas_volume)
{
    if (n_bins < 1 || !(height_max > height_min)) return BFB_BED_BAD_INPUT;
    for (size_t i = 0; i < n_cells; ++i) {
        if (!isfinite(height[i]) || !isfinite(gas_fraction[i])) return BFB_BED_BAD_INPUT;
        const long bin = bfb_bed_profile_bin(height[i], height_min, height_max, n_bins);
        if (bin < 0) continue;
        bin_volume[bin] += volume[i];
        bin_gas_volume[bin] += volume[i] * gas_fraction[i];
    }
    return BFB_BED_OK;
}

int bfb_bed_expansion_height(int n_bins, double height_min, double height_max,
                             const double *bin_volume, const double *bin_gas_volume,
                             double threshold, double *section_mean, double *bed_height)
{
    if (n_bins < 1 || !(height_max > height_min)) return BFB_BED_BAD_INPUT;
    const double width = (height_max - height_min) / n_bins;
    double previous_mean = NAN, previous_centre = height_min;
    *bed_height = height_max;
    int status = BFB_BED_NOT_REACHED;
    for (int b = 0; b < n_bins; ++b) {
        const double mean = bin_volume[b] > 0.0 ? bin_gas_volume[b] / bin_volume[b] : NAN;
        if (section_mean) section_mean[b] = mean;
        if (status == BFB_BED_OK || isnan(mean)) continue;
        const double centre = height_min + (b + 0.5) * width;
        if (mean >= threshold) {
            if (isnan(previous_mean)) {
                *bed_height = height_min; /* the lowest section is already that dilute */
            } else {
                const double f = (threshold - previous_mean) / (mean - previous_mean);
                *bed_height = previous_centre + f * (centre - previous_centre);
            }
            status = BFB_BED_OK;
        }
        previous_mean = mean;
        previous_centre = centre;
    }
    return status;
}

int bfb_bed_surface_from_top(int n_bins, double height_min, double height_max,
                             const double *bin_volume, const double *bin_gas_volume,
                             double threshold, double *bed_height)
{
    if (n_bins < 1 || !(height_max > height_min)) return BFB_BED_BAD_INPUT;
    const double width = (height_max - height_min) / n_bins;
    /* the dilute section met last while going down, i.e. the lowest of the run of
     * sections at or above the threshold that reaches the top */
    double above_mean = NAN, above_centre = height_max;
    for (int b = n_bins - 1; b >= 0; --b) {
        if (!(bin_volume[b] > 0.0)) continue;
        const double mean = bin_gas_volume[b] / bin_volume[b];
        const double centre = height_min + (b + 0.5) * width;
        if (mean < threshold) {
            if (isnan(above_mean)) {
                *bed_height = height_max; /* dense up to the top: no surface in range */
                return BFB_BED_NOT_REACHED;
            }
            const double f = (threshold - mean) / (above_mean - mean);
            *bed_height = centre + f * (above_centre - centre);
            return BFB_BED_OK;
        }
        above_mean = mean;
        above_centre = centre;
    }
    *bed_height = height_min; /* every section is that dilute */
    return BFB_BED_OK;
}
