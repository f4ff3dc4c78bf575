/*
 * depthcue: the standard depth-cue atmosphere. Between mindistance and maxdistance (in the
 * normalized depth of depth(P)) the colour blends linearly toward `background`, and the
 * opacity toward 1.
 * Exercises: a volume shader reading and writing Ci and Oi, depth(), clamp(), mix().
 */
volume depthcue(
    float mindistance = 0;
    float maxdistance = 1;
    color background = 0;)
{
    float d = clamp((depth(P) - mindistance) / (maxdistance - mindistance), 0, 1);

    Ci = mix(Ci, background, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}
