/*
 * literals_numeric: every numeric literal form. All numbers are floats in RSL; the integer
 * forms are read as in C (0x1F hexadecimal, 017 octal, 'a' a character code).
 * Exercises: 1, 1., .5, 1.5e-3, 2E4, 1.5E+2, 2.5e0, 1f, 2.5F, 0x1F, 0X10, 017, 0, 'a'.
 * Expected: Ci = (2.5, 3.5 + 150 + 2.5 + 16 = 172, 144), Oi = (2.5, 0, 1).
 */
surface literals_numeric()
{
    float a = 1;          /* 1 */
    float b = 1.;         /* 1 */
    float c = .5;         /* 0.5 */
    float d = 1.5e-3;     /* 0.0015 */
    float e = 2E4;        /* 20000 */
    float e2 = 1.5E+2;    /* 150 */
    float e3 = 2.5e0;     /* 2.5 */
    float f = 1f;         /* 1: float suffix */
    float f2 = 2.5F;      /* 2.5 */
    float g = 0x1F;       /* 31 */
    float g2 = 0X10;      /* 16 */
    float h = 017;        /* 15: octal, as in C */
    float z = 0;          /* 0 */
    float k = 'a';        /* 97 */

    Ci = color(a + b + c,
               d * 1000 + e / 10000 + e2 + e3 + g2,
               f + g + h + k + z);
    Oi = color(f2, z, a);
}
