/*
 * seed_gather_pointcloud: the seed's point cloud gather (its Example 6.1): up to 32 points
 * of a point cloud around the shading point, saved in object space, are averaged with a
 * gaussian weight of their distance.
 * Exercises: a gather category built with concat(), a "radius" input parameter, "point:"
 * outputs, exp(), distance(), a doubled `;` (an empty statement, kept from the seed).
 * Fixes against the seed: `texturename` is a shader parameter (the seed's fragment leaves
 * it undeclared); `category` is declared uniform (a category must be the same for the whole
 * grid); the final line, commented "normalize final color", multiplied by the total weight
 * and now divides by it (guarded against no points found).
 */
surface seed_gather_pointcloud(string texturename = "colors.ptc";)
{
    point object_P = transform("object", P);
    normal object_N = ntransform("object", N);
    uniform string category = concat("pointcloud", ":", texturename);
    color surface_color = 1, sum_color = 0;
    float total_atten = 0;
    point position = 0;;
    float point_radius;
    uniform float radius = 0.1;

    gather(category, object_P, object_N, PI, 32,
           "point:surface_color", surface_color,
           "radius", radius,
           "point:position", position)
    {
        float dist = distance(object_P, position);
        dist = 2 * dist / radius;
        float gaussian_atten = exp(-2. * dist * dist);
        total_atten += gaussian_atten;
        sum_color += gaussian_atten * surface_color;
    }

    /* normalize final color */
    if (total_atten > 0)
        sum_color /= total_atten;

    Ci = sum_color;
    Oi = 1;
}
