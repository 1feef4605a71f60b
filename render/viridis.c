/* viridis: the perceptually uniform colour map of matplotlib (S. van der
 * Walt and N. Smith, 2015), as its nine published eighth-step colours,
 * linearly interpolated. Used for the umbilical tension and its colour bar. */
#include "render.h"

static const unsigned char VIRIDIS9[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},
                                             {49, 104, 142}, {38, 130, 142}, {31, 158, 137},
                                             {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};

void gs_viridis(double t, double rgb[3])
{
    if (!(t > 0.0)) t = 0.0;
    if (t > 1.0) t = 1.0;
    double x = t * 8.0;
    int i = (int)x;
    if (i > 7) i = 7;
    double f = x - i;
    for (int c = 0; c < 3; c++) rgb[c] = ((1.0 - f) * VIRIDIS9[i][c] + f * VIRIDIS9[i + 1][c]) / 255.0;
}
