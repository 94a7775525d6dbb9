package org.visitortracker.pipeline;

import java.nio.file.Path;

/**
 * What to run on, as the launcher's options give it. {@code source} null with {@code detections}: boxes
 * alone (frame rate and size from {@code seqinfo}).
 */
public record RunSpec(String source, Path detections, Path seqinfo, String sequenceName, int maxFrames) {
}
