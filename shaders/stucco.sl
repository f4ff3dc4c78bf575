/*
 * stucco: a displacement that raises stucco-like bumps, the displacement half of the seed
 * chapter's plastic_stucco class written as a traditional shader. The bump height is
 * Km * noise(PP * frequency)^power, with PP the point in shader space, so the pattern sticks
 * to the object; a larger power leaves fewer, sharper bumps.
 * Exercises: transform() to a named space, a float-typed noise() cast, pow(),
 * calculatenormal().
 */
displacement stucco(
    float Km = 0.05;
    float power = 5;
    float frequency = 10;)
{
    point PP = transform("shader", P);
    float magnitude = pow(float noise(PP * frequency), power);

    P += Km * magnitude * normalize(N);
    N = calculatenormal(P);
}
