package org.visitortracker.mot;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;

/** Reads and writes MOTChallenge text files (gt.txt, det.txt, results). CRLF and blank lines are accepted. */
public final class MotFile {
    private MotFile() {}

    public static List<MotRow> read(Path file) {
        List<MotRow> rows = new ArrayList<>();
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String raw;
            int lineNo = 0;
            while ((raw = in.readLine()) != null) {
                lineNo++;
                String line = raw.strip();
                if (line.isEmpty()) continue;
                rows.add(parse(file, lineNo, line));
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return rows;
    }

    static MotRow parse(Path file, int lineNo, String line) {
        // MOTChallenge files are comma separated; some tools write spaces too.
        String[] f = line.split("\\s*[,\\s]\\s*");
        if (f.length < 6) {
            throw new MotFormatException(file, lineNo, "expected at least 6 comma-separated fields, got " + f.length + ": '" + line + "'");
        }
        try {
            double frameD = Double.parseDouble(f[0]);
            double idD = Double.parseDouble(f[1]);
            if (frameD != Math.rint(frameD) || idD != Math.rint(idD)) {
                throw new MotFormatException(file, lineNo, "frame and id must be whole numbers: '" + line + "'");
            }
            double w = Double.parseDouble(f[4]);
            double h = Double.parseDouble(f[5]);
            if (!Double.isFinite(w) || !Double.isFinite(h) || w < 0 || h < 0) {
                throw new MotFormatException(file, lineNo, "box width and height must be finite and >= 0: '" + line + "'");
            }
            double conf = f.length > 6 ? Double.parseDouble(f[6]) : 1;
            double x = f.length > 7 ? Double.parseDouble(f[7]) : -1;
            double y = f.length > 8 ? Double.parseDouble(f[8]) : -1;
            double z = f.length > 9 ? Double.parseDouble(f[9]) : -1;
            return new MotRow((int) frameD, (int) idD,
                    new BoundingBox(Double.parseDouble(f[2]), Double.parseDouble(f[3]), w, h), conf, x, y, z);
        } catch (NumberFormatException e) {
            throw new MotFormatException(file, lineNo, "not a number in '" + line + "'");
        }
    }

    /** Rows grouped by frame, frames ascending. */
    public static TreeMap<Integer, List<MotRow>> byFrame(List<MotRow> rows) {
        TreeMap<Integer, List<MotRow>> m = new TreeMap<>();
        for (MotRow r : rows) m.computeIfAbsent(r.frame(), k -> new ArrayList<>()).add(r);
        return m;
    }

    /** det.txt rows as detections per frame, keeping those with score >= minScore. */
    public static TreeMap<Integer, List<Detection>> readDetections(Path file, double minScore) {
        TreeMap<Integer, List<Detection>> m = new TreeMap<>();
        for (MotRow r : read(file)) {
            if (r.conf() >= minScore) {
                m.computeIfAbsent(r.frame(), k -> new ArrayList<>()).add(new Detection(r.frame(), r.box(), r.conf()));
            }
        }
        return m;
    }

    public static String format(TrackedObject t) {
        BoundingBox b = t.box();
        return String.format(Locale.ROOT, "%d,%d,%.2f,%.2f,%.2f,%.2f,%.4f,-1,-1,-1",
                t.frame(), t.visitorId(), b.x(), b.y(), b.width(), b.height(), t.confidence());
    }

    /** Writes results sorted by frame then id, as MOTChallenge submissions expect. */
    public static void writeResults(Path file, List<TrackedObject> objects) {
        List<TrackedObject> sorted = new ArrayList<>(objects);
        sorted.sort((a, b) -> a.frame() != b.frame() ? Integer.compare(a.frame(), b.frame()) : Integer.compare(a.visitorId(), b.visitorId()));
        try {
            if (file.getParent() != null) Files.createDirectories(file.getParent());
            try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
                for (TrackedObject t : sorted) {
                    out.write(format(t));
                    out.write('\n');
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    public static Map<Integer, List<MotRow>> readByFrame(Path file) {
        return byFrame(read(file));
    }
}
