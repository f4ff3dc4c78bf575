/*
 * pragma_annotation: #pragma lines as shader libraries use them: annotations for a user
 * interface (one naming the shader, one per parameter, with UTF-8 text in the string),
 * #pragma nolint, an unknown pragma, and pragmas between parameters and inside the body.
 * Pragmas do not change the code.
 * Exercises: #pragma annotation, #pragma nolint, unknown pragmas, UTF-8 in pragma strings.
 * Expected: Ci = Cs * 0.5, Oi = Os.
 */
#pragma annotation "gui" "label=Annotated matte;category=tests"
#pragma annotation Kd "gadgettype=floatslider;min=0;max=1;label=Épaisseur — diffuse ✓"
#pragma nolint
#pragma some_vendor_option on

surface pragma_annotation(
    float Kd = 0.5;
#pragma annotation tint "gadgettype=colorslider;label=Teinte"
    color tint = 1;)
{
#pragma nolint 2
    Ci = Cs * tint * Kd;
    Oi = Os;
}
