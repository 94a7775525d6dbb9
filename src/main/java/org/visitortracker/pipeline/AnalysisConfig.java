package org.visitortracker.pipeline;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * Settings of the analysis agents (speed, direction, depth, behaviour prediction, visitor agents),
 * keys {@code analysis.*}, documented in agents.properties.
 */
public record AnalysisConfig(
        double speedLimit,
        double speedLimitPixels,
        double speedRearmRatio,
        double speedAlarmSeconds,
        int kinematicsWindow,
        double directionMinSpeed,
        double cameraHeight,
        double cameraTiltDegrees,
        double focalPixels,
        double cameraGroundX,
        double cameraGroundY,
        int predictionWindow,
        int predictionHorizon,
        double predictionDamping,
        boolean visitorAgents,
        int visitorAgentsMax) {

    public static final String PREFIX = "analysis.";

    public AnalysisConfig {
        if (speedRearmRatio > 1) throw new ConfigException(PREFIX + "speed-rearm-ratio", "must be <= 1");
        if (Double.isNaN(cameraGroundX) != Double.isNaN(cameraGroundY)) {
            throw new ConfigException(PREFIX + "camera-ground-x", "set both camera-ground-x and camera-ground-y, or neither");
        }
    }

    public static AnalysisConfig defaults() {
        return from(Settings.empty());
    }

    public static AnalysisConfig from(Settings s) {
        return new AnalysisConfig(
                s.getDouble(PREFIX + "speed-limit", 2.5, 0, 1e6),
                s.getDouble(PREFIX + "speed-limit-pixels", 400, 0, 1e6),
                s.getDouble(PREFIX + "speed-rearm-ratio", 0.8, 0, 1),
                s.getDouble(PREFIX + "speed-alarm-seconds", 1.0, 0, 3600),
                s.getInt(PREFIX + "kinematics-window", 7, 2, 1000),
                s.getDouble(PREFIX + "direction-min-speed", 0.02, 0, 1e6),
                s.getDouble(PREFIX + "camera-height", 10, 0.1, 1000),
                s.getDouble(PREFIX + "camera-tilt-degrees", 30, 0, 90),
                s.getDouble(PREFIX + "focal-pixels", 800, 1, 1e5),
                s.getDouble(PREFIX + "camera-ground-x", Double.NaN, -1e7, 1e7),
                s.getDouble(PREFIX + "camera-ground-y", Double.NaN, -1e7, 1e7),
                s.getInt(PREFIX + "prediction-window", 7, 2, 1000),
                s.getInt(PREFIX + "prediction-horizon", 7, 1, 1000),
                s.getDouble(PREFIX + "prediction-damping", 0.9, 0.01, 1),
                s.getBoolean(PREFIX + "visitor-agents", true),
                s.getInt(PREFIX + "visitor-agents-max", 200, 0, 100000));
    }
}
