// No guard of its own: include-once keeps the second #include from redefining this.
float commonValue() { return 0.125; }
