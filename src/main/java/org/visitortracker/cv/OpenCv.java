package org.visitortracker.cv;

import org.opencv.core.Core;

import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Loads Debian's OpenCV native library once. {@code java.library.path} is tried first, then
 * Debian's {@code /usr/lib/jni}, so the launcher and tests need no extra flag.
 */
public final class OpenCv {
    private static volatile boolean loaded;

    private OpenCv() {}

    public static synchronized void load() {
        if (loaded) return;
        // OpenCV's native log level is read from OPENCV_LOG_LEVEL, which the launcher and Surefire set to ERROR.
        try {
            System.loadLibrary(Core.NATIVE_LIBRARY_NAME);
        } catch (UnsatisfiedLinkError e) {
            Path debian = Path.of("/usr/lib/jni", "lib" + Core.NATIVE_LIBRARY_NAME + ".so");
            if (!Files.exists(debian)) {
                throw new IllegalStateException("OpenCV native library " + Core.NATIVE_LIBRARY_NAME
                        + " not found; install Debian's libopencv-java (bin/setup does)", e);
            }
            System.load(debian.toString());
        }
        loaded = true;
    }
}
