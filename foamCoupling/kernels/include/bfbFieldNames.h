/* bfbFieldNames.h -- names of the fields one OpenFOAM component of BFBcoupling registers
 * and another looks up (the coupling and the fvOptions are separate libraries). */
#ifndef BFB_FIELD_NAMES_H
#define BFB_FIELD_NAMES_H

/* Registered by the CFD-DEM coupling when gas and particles exchange heat, for each cell
 * at the start of the step:
 *   the particles' h A-weighted mean temperature, K (the gas's temperature where the
 *   cell holds no particles), and their sum h_i A_i per cell volume, W/(m3 K). */
#define BFB_FIELD_PARTICLE_TEMPERATURE "particleTemperature"
#define BFB_FIELD_PARTICLE_HEAT_TRANSFER "particleHeatTransfer"

#endif
