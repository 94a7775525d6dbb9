package org.visitortracker.mot;

import java.nio.file.Path;

/** A malformed MOTChallenge file; the message names the file and the 1-based line. */
public class MotFormatException extends RuntimeException {
    private final Path file;
    private final int line;

    public MotFormatException(Path file, int line, String problem) {
        super(file + ":" + line + ": " + problem);
        this.file = file;
        this.line = line;
    }

    public Path file() { return file; }
    public int line() { return line; }
}
