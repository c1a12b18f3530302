// No guard: include-once semantics keep the second #include from redefining this.
float commonValue() { return 0.125; }
