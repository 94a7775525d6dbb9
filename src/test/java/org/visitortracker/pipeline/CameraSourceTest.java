package org.visitortracker.pipeline;

import com.sun.net.httpserver.HttpServer;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;
import org.visitortracker.cv.OpenCv;

import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicInteger;

import static org.junit.jupiter.api.Assertions.*;

/**
 * A camera over HTTP MJPEG (multipart/x-mixed-replace, as IP cameras serve it) on loopback, read through
 * OpenCV's FFmpeg backend; the server drops the stream after a few frames, and the reader reconnects.
 */
class CameraSourceTest {
    static final int FRAMES_PER_CONNECTION = 12;
    HttpServer server;
    final AtomicInteger connections = new AtomicInteger();

    static byte[] jpeg(int k) {
        Mat m = new Mat(120, 160, CvType.CV_8UC3, new Scalar(40, 40, 40));
        Imgproc.circle(m, new Point(10 + k * 5 % 140, 60), 8, new Scalar(0, 200, 255), -1);
        MatOfByte b = new MatOfByte();
        Imgcodecs.imencode(".jpg", m, b);
        return b.toArray();
    }

    void serve(int maxConnections) throws Exception {
        server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        server.createContext("/stream.mjpg", ex -> {
            int c = connections.incrementAndGet();
            if (c > maxConnections) {
                ex.sendResponseHeaders(503, -1);
                ex.close();
                return;
            }
            ex.getResponseHeaders().add("Content-Type", "multipart/x-mixed-replace; boundary=vtframe");
            ex.sendResponseHeaders(200, 0);
            try (OutputStream out = ex.getResponseBody()) {
                for (int k = 0; k < FRAMES_PER_CONNECTION; k++) {
                    byte[] j = jpeg(k);
                    out.write(("--vtframe\r\nContent-Type: image/jpeg\r\nContent-Length: " + j.length + "\r\n\r\n").getBytes(StandardCharsets.US_ASCII));
                    out.write(j);
                    out.write("\r\n".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                }
            } catch (java.io.IOException dropped) {
                // the reader may close first
            }
        });
        server.start();
    }

    String url() {
        return "http://127.0.0.1:" + server.getAddress().getPort() + "/stream.mjpg";
    }

    @AfterEach
    void stop() {
        if (server != null) server.stop(0);
    }

    @Test
    void readsAnMjpegCameraAndReconnectsWhenItDrops() throws Exception {
        OpenCv.load();
        serve(2);
        int frames = 0;
        try (Stages.FrameReader r = FrameReaders.open(url(), new org.visitortracker.core.detect.FrameSourceConfig(1, 4, 3, 25))) {
            Mat m = new Mat();
            while (r.next(m)) {
                assertEquals(160, m.cols());
                assertEquals(120, m.rows());
                frames++;
            }
            assertTrue(r.reconnects() >= 1, "reconnects: " + r.reconnects());
        }
        // FFmpeg's MJPEG demuxer may hold back the last part of a dropped stream
        assertTrue(frames >= FRAMES_PER_CONNECTION * 2 - 4 && frames <= FRAMES_PER_CONNECTION * 2,
                "frames read over two connections: " + frames);
    }

    @Test
    void anUnreachableCameraIsAClearError() {
        OpenCv.load();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> FrameReaders.open("http://127.0.0.1:9/none.mjpg", org.visitortracker.core.detect.FrameSourceConfig.defaults()));
        assertTrue(e.getMessage().startsWith("cannot open camera http://127.0.0.1:9/none.mjpg"), e.getMessage());
    }
}
