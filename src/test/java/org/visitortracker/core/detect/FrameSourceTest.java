package org.visitortracker.core.detect;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.videoio.VideoWriter;
import org.visitortracker.cv.OpenCv;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class FrameSourceTest {
    static {
        OpenCv.load();
    }

    private static final FrameSourceConfig CFG = FrameSourceConfig.defaults();

    @Test
    void readsTheFirstFramesOfThePetsVideo() {
        Path video = Path.of(System.getProperty("project.basedir", "."), "data/vtest.avi");
        Assumptions.assumeTrue(Files.exists(video), "data/vtest.avi absent (bin/setup fetches it)");
        try (FrameSource src = FrameSource.open(video.toString(), CFG)) {
            assertEquals(FrameSource.Kind.FILE, src.kind());
            // the AVI container says 10 fps; PETS09-S2L1 was shot at 7 (seqinfo.ini): the source reports what it is told
            assertEquals(10, src.frameRate(), 1e-6);
            assertEquals(768, src.width());
            assertEquals(576, src.height());
            Mat f = new Mat();
            for (int i = 0; i < 5; i++) {
                assertTrue(src.read(f));
                assertEquals(CvType.CV_8UC3, f.type());
                assertEquals(768, f.cols());
            }
            assertEquals(5, src.framesRead());
            assertEquals(0, src.reconnects());
        }
    }

    @Test
    void readsAnImageFolderSortedByName(@TempDir Path dir) throws Exception {
        Path img1 = Files.createDirectories(dir.resolve("SEQ/img1"));
        Files.writeString(dir.resolve("SEQ/seqinfo.ini"), "[Sequence]\nname=SEQ\nframeRate=14\nseqLength=3\nimWidth=64\nimHeight=48\n");
        // written out of order: the folder must be read by name
        for (int i : new int[]{3, 1, 2}) {
            Imgcodecs.imwrite(img1.resolve(String.format("%06d.png", i)).toString(), new Mat(48, 64, CvType.CV_8UC3, new Scalar(10 * i, 0, 0)));
        }
        Files.writeString(img1.resolve("notes.txt"), "not an image");
        try (FrameSource src = FrameSource.open(img1.toString(), CFG)) {
            assertEquals(FrameSource.Kind.FOLDER, src.kind());
            assertEquals(14, src.frameRate());
            assertEquals(64, src.width());
            assertEquals(48, src.height());
            assertEquals(3, src.length());
            Mat f = new Mat();
            List<Double> blue = new ArrayList<>();
            while (src.read(f)) blue.add(f.get(0, 0)[0]);
            assertEquals(List.of(10.0, 20.0, 30.0), blue);
        }
    }

    @Test
    void missingOrUnreadableSourcesFailWithOneLine(@TempDir Path dir) throws Exception {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> FrameSource.open(dir.resolve("nope.avi").toString(), CFG));
        assertTrue(e.getMessage().startsWith("video file not found"), e.getMessage());
        Path junk = Files.writeString(dir.resolve("junk.avi"), "this is not a video");
        e = assertThrows(IllegalArgumentException.class, () -> FrameSource.open(junk.toString(), CFG));
        assertFalse(e.getMessage().contains("\n"));
        Path empty = Files.createDirectories(dir.resolve("empty"));
        e = assertThrows(IllegalArgumentException.class, () -> FrameSource.open(empty.toString(), CFG));
        assertTrue(e.getMessage().startsWith("no images"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> FrameSource.open("", CFG));
        assertEquals("rtsp://admin:***@cam/1", FrameSource.redact("rtsp://admin:secret@cam/1"));
    }

    /** A short clip stands in for a camera: its end is a dropped stream, reopening it a reconnect. */
    @Test
    void aDroppedCameraIsReopenedWithBackoffAndCounted(@TempDir Path dir) throws Exception {
        Path clip = dir.resolve("clip.avi");
        VideoWriter w = new VideoWriter(clip.toString(), VideoWriter.fourcc('M', 'J', 'P', 'G'), 10, new Size(64, 48));
        Assumptions.assumeTrue(w.isOpened(), "no MJPG writer in this OpenCV build");
        for (int i = 0; i < 3; i++) w.write(new Mat(48, 64, CvType.CV_8UC3, new Scalar(50 * i, 100, 0)));
        w.release();
        List<Long> waits = new ArrayList<>();
        FrameSourceConfig cfg = new FrameSourceConfig(100, 250, 3, 25);
        try (FrameSource src = new FrameSource(clip.toString(), FrameSource.Kind.CAMERA, cfg, waits::add)) {
            Mat f = new Mat();
            for (int i = 0; i < 5; i++) assertTrue(src.read(f), "frame " + i);
            assertTrue(src.reconnects() >= 1);
            int before = src.reconnects();
            Files.delete(clip); // the camera is gone for good
            while (src.read(f)) {
                // drain what is left of the open stream
            }
            assertEquals(before + 3, src.reconnects(), "gives up after maxReconnects attempts");
            // initial wait, doubled, then capped at the maximum
            assertEquals(List.of(100L, 200L, 250L), waits.subList(waits.size() - 3, waits.size()));
        }
    }
}
