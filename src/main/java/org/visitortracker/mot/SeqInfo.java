package org.visitortracker.mot;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

/** The {@code [Sequence]} section of a MOTChallenge {@code seqinfo.ini}. */
public record SeqInfo(String name, String imageDir, double frameRate, int length, int width, int height, String imageExt) {

    public static SeqInfo read(Path ini) {
        Map<String, String> kv = new HashMap<>();
        try {
            for (String raw : Files.readAllLines(ini)) {
                String line = raw.strip();
                int eq = line.indexOf('=');
                if (line.isEmpty() || line.startsWith("[") || line.startsWith(";") || eq < 0) continue;
                kv.put(line.substring(0, eq).strip().toLowerCase(), line.substring(eq + 1).strip());
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + ini + ": " + e.getMessage(), e);
        }
        try {
            return new SeqInfo(
                    kv.getOrDefault("name", ini.toAbsolutePath().getParent().getFileName().toString()),
                    kv.getOrDefault("imdir", "img1"),
                    Double.parseDouble(require(kv, "framerate", ini)),
                    Integer.parseInt(require(kv, "seqlength", ini)),
                    Integer.parseInt(require(kv, "imwidth", ini)),
                    Integer.parseInt(require(kv, "imheight", ini)),
                    kv.getOrDefault("imext", ".jpg"));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(ini + ": not a number: " + e.getMessage());
        }
    }

    private static String require(Map<String, String> kv, String key, Path ini) {
        String v = kv.get(key);
        if (v == null) throw new IllegalArgumentException(ini + ": missing key '" + key + "' in [Sequence]");
        return v;
    }
}
