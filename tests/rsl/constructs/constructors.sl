/*
 * constructors: every typed constructor, with and without a space name, on a triple, on a
 * scalar and on sixteen values.
 * Exercises: color(...), color "rgb" (...), color "hsv" (...), color 0.5, point(...),
 * point "world" (...), point 0, vector(...), vector "object" (...), normal(...),
 * normal "world" (...), normal 0, matrix "object" 1, matrix (16 values),
 * matrix "world" (16 values), matrix 2, float 3.
 * Expected with every named space equal to current: hsv (0, 1, 1) is rgb (1, 0, 0), so
 * Ci = (1, 0, 0) * 2 / 2 + (c1 - c2) = (1, 0, 0); Oi = (2, 1, 3).
 */
surface constructors()
{
    color c1 = color(1, 0.5, 0.25);
    color c2 = color "rgb" (1, 0.5, 0.25);
    color c3 = color "hsv" (0, 1, 1);
    color c4 = color 0.5;
    point p1 = point(1, 2, 3);
    point p2 = point "world" (1, 2, 3);
    point p3 = point 0;
    vector v1 = vector(0, 1, 0);
    vector v2 = vector "object" (0, 1, 0);
    normal n1 = normal(0, 0, 1);
    normal n2 = normal "world" (0, 0, 1);
    normal n3 = normal 0;
    matrix m1 = matrix "object" 1;
    matrix m2 = matrix (1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1);
    matrix m3 = matrix "world" (1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1);
    matrix m4 = matrix 2;
    float f1 = float 3;

    Ci = c3 * comp(m4, 0, 0) / 2 + (c1 - c2) + c4 * 0 + (p1 - p2) . v1 * 0;
    Oi = color(p1 . v2,
               n2 . n1,
               length(p3) + length(n3) + comp(m1, 3, 3) + comp(m2, 1, 1) + comp(m3, 2, 2)
                   + (f1 - 3) + length(v1) - 1);
}
