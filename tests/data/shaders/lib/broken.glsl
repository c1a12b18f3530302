// Line 4 has a syntax error; the lines around it are fine.
float broken() {
    float x = 1.0;
    float y = 2.0 +* 3.0;
    return x + y;
}
