/*
 * texture_channel: the channel selector of texture, environment and shadow, written as an
 * index on the map name (a literal or a variable), with a literal and a parameter channel,
 * with and without coordinates, with the four-corner form and with optional parameters.
 * Exercises: `texture("map"[1], s, t)`, `texture(name[channel])`, `environment("m"[2], D)`,
 * `shadow("m"[0], P)`, name/value pairs after the coordinates.
 * The maps do not exist: a good runtime warns and returns 0 (or the "fill" value).
 */
surface texture_channel(
    string mapname = "missing_color.tex";
    float channel = 1;)
{
    float g = float texture("missing_color.tex"[1], s, t);
    float h = float texture(mapname[channel], s, t);
    float nocoords = float texture(mapname[2]);
    color c = color texture(mapname[0], s, t, "blur", 0.01, "filter", "gaussian");
    float quad = float texture(mapname[0], s, t, s + 0.1, t, s + 0.1, t + 0.1, s, t + 0.1);
    float e = float environment("missing_sky.env"[2], vector(0, 0, 1));
    float sh = shadow("missing_key.shd"[0], P, "samples", 4, "bias", 0.01);
    float filled = float texture(mapname[3], s, t, "fill", 1);

    Ci = c + color(g, h, nocoords) + (quad + e + sh) * 0;
    Oi = filled;
}
