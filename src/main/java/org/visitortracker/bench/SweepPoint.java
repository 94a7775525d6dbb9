package org.visitortracker.bench;

/** One point of the similarity-threshold sweep (the paper's Table 2): a method, a sequence, a threshold and its run. */
public record SweepPoint(String method, String sequence, double threshold, RunResult result) {
}
