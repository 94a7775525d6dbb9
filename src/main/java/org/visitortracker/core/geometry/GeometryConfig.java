package org.visitortracker.core.geometry;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

import java.nio.file.Path;

/**
 * Where a camera's ground-plane calibration is ({@code geometry.calibration}, a path relative to the working
 * directory; empty = none, which limits the detector to {@code detector.method=contour}).
 */
public record GeometryConfig(String calibration) {

    public static final String KEY = "geometry.calibration";

    public static GeometryConfig from(Settings s) {
        return new GeometryConfig(s.getString(KEY, ""));
    }

    /** The calibration, or null when none is configured. */
    public Calibration load() {
        if (calibration.isBlank()) return null;
        try {
            return Calibration.load(Path.of(calibration));
        } catch (IllegalArgumentException e) {
            throw new ConfigException(KEY, e.getMessage());
        }
    }
}
