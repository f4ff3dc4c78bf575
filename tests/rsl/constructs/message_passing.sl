/*
 * message_passing: the message passing and information functions, several of which are
 * named like shader types (surface, displacement, atmosphere, lightsource): each takes a
 * name and an output variable, returns 1 and writes the variable when found, or returns 0
 * and leaves it alone. Also shadername() with and without an argument.
 * Exercises: displacement(), atmosphere(), attribute(), option() into an array,
 * rendererinfo(), textureinfo(), lightsource() inside illuminance, incident(), opposite(),
 * shadername(), keywords used as function names.
 * Expected under rslc shade without other shaders: every lookup of another shader's
 * parameter fails and keeps its default, so Ci = (0, 0, 0) + found_format * 0 and the
 * shader name is "message_passing": Oi = (1, 1, 1).
 */
surface message_passing()
{
    float km = 0, fogdist = 0, rate = 0, sides = 0, ior = 0, ext = 0;
    uniform float fmt[3] = { 0, 0, 0 };
    uniform float res[2] = { 0, 0 };
    string renderer = "", me = "", disp = "";

    float found_km = displacement("Km", km);
    float found_fog = atmosphere("distance", fogdist);
    float found_rate = attribute("ShadingRate", rate) + attribute("Sides", sides);
    float found_format = option("Format", fmt);
    float found_renderer = rendererinfo("renderer", renderer);
    float found_res = textureinfo("missing_map.tex", "resolution", res);
    float found_ior = incident("ior", ior) + opposite("ior", ext);

    color lit = 0;
    illuminance(P) {
        float nondiffuse = 0;
        if (lightsource("__nondiffuse", nondiffuse) == 0 || nondiffuse == 0)
            lit += Cl;
    }

    me = shadername();
    disp = shadername("displacement");

    Ci = color(km + fogdist, found_km + found_fog + found_res + found_ior, ior + ext)
         + lit + found_format * 0 + found_rate * 0 + found_renderer * 0;
    Oi = me == "message_passing" && disp == "" ? 1 : 0;
}
