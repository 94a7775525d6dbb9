package org.visitortracker.core.model;

public enum EventType { ARRIVAL, DEPARTURE, SPEED_ALARM, LOST, RECOVERED }
