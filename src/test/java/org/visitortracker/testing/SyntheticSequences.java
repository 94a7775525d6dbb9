package org.visitortracker.testing;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/**
 * The scorer's hand-written test sequences ({@code parity/<set>/sequences/<SEQ>.gt.txt} and
 * {@code <SEQ>.seqinfo.ini}) laid out as a MOTChallenge root ({@code <SEQ>/gt/gt.txt}, {@code <SEQ>/seqinfo.ini})
 * in a temporary folder. Kept flat in the repository so that they cannot be taken for benchmark data.
 */
public final class SyntheticSequences {
    private SyntheticSequences() {}

    public static Path motRoot(Path sequences, Path into) {
        try (Stream<Path> files = Files.list(sequences)) {
            for (Path f : (Iterable<Path>) files::iterator) {
                String name = f.getFileName().toString();
                if (name.endsWith(".gt.txt")) {
                    Path gt = into.resolve(name.substring(0, name.length() - ".gt.txt".length())).resolve("gt/gt.txt");
                    Files.createDirectories(gt.getParent());
                    Files.copy(f, gt);
                } else if (name.endsWith(".seqinfo.ini")) {
                    Path ini = into.resolve(name.substring(0, name.length() - ".seqinfo.ini".length())).resolve("seqinfo.ini");
                    Files.createDirectories(ini.getParent());
                    Files.copy(f, ini);
                }
            }
            return into;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
