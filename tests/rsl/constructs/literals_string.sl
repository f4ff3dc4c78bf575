/*
 * literals_string: string literals: the C escapes \n \t \r \" \\ and \', the empty string,
 * comment markers inside strings (not comments), and adjacent literals joined into one,
 * also across lines and around escapes.
 * Exercises: string escapes, adjacent literal joining, == and != on strings, concat().
 * Expected: every one of the 8 checks holds, so Ci = (1, 1, 1). The printf prints one
 * line per point: "tab<TAB>quote\"back\\slash" with the escapes resolved.
 */
surface literals_string()
{
    string joined = "ab" "cd";
    string spread = "one, "
                    "two";
    float ok = 0;

    if (joined == "abcd") ok += 1;
    if (joined == concat("ab", "cd")) ok += 1;
    if (spread == "one, two") ok += 1;
    if ("\\n" != "\n") ok += 1;
    if ("say \"hi\"" == concat("say ", "\"hi\"")) ok += 1;
    if ("// not a comment" == "//" " not a comment") ok += 1;
    if ("/* nor this */" == "/* nor" " this */") ok += 1;
    if ("" == "" "" && "it\'s" == "it's" && "\t\r" != "") ok += 1;

    printf("tab\tquote\"back\\slash\n");
    Ci = ok / 8;
    Oi = 1;
}
