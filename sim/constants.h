/* constants: the physical constants of the model (docs/model.md). */
#ifndef GS_CONSTANTS_H
#define GS_CONSTANTS_H

#define GS_RHO_KG_M3 1025.0
#define GS_G_M_S2    9.81
#define GS_PI        3.14159265358979323846
#define GS_DEG       (GS_PI / 180.0)

#endif
