<?xml version="1.0" encoding="UTF-8"?>
<!-- Default logging of the Goal Manager: level name first, then the goal id (ThreadContext key "goal")
     when the line belongs to a goal. Override with -Dlog4j2.configurationFile=FILE.
     stdout carries only op:log lines (logger "asl"); everything else goes to stderr. -->
<Configuration status="WARN" shutdownHook="disable">
  <Appenders>
    <Console name="stdout" target="SYSTEM_OUT">
      <PatternLayout pattern="%-5level %notEmpty{[goal %X{goal}] }%msg%n"/>
    </Console>
    <Console name="stderr" target="SYSTEM_ERR">
      <PatternLayout pattern="%-5level %d{HH:mm:ss.SSS} [%t] %c{1} %notEmpty{[goal %X{goal}] }%msg%n"/>
    </Console>
  </Appenders>
  <Loggers>
    <!-- op:log lines: one line per call on stdout, level name then the message. -->
    <Logger name="asl" level="trace" additivity="false">
      <AppenderRef ref="stdout"/>
    </Logger>
    <!-- -belief: every change of the belief. -->
    <Logger name="belief" level="info" additivity="false">
      <AppenderRef ref="stderr"/>
    </Logger>
    <!-- HTTP API (-port): one line per request; server errors come through the root logger. -->
    <Logger name="io.goalmanager.service.access" level="info" additivity="false">
      <AppenderRef ref="stderr"/>
    </Logger>
    <!-- Remote components (-grpcport, RemoteComponent): attached, gone, refused. -->
    <Logger name="io.goalmanager.remote" level="info" additivity="false">
      <AppenderRef ref="stderr"/>
    </Logger>
    <!-- PDDL4J (the planner) logs an ERROR on every search because it measures memory with a Java
         agent that is not installed; nothing is wrong, so that logger is off. -->
    <Logger name="fr.uga.pddl4j.util.MemoryAgent" level="off"/>
    <!-- Jetty (the HTTP server) logs through SLF4J, which log4j-slf4j2-impl hands to log4j2: warnings only. -->
    <Logger name="org.eclipse.jetty" level="warn"/>
    <Root level="warn">
      <AppenderRef ref="stderr"/>
    </Root>
  </Loggers>
</Configuration>
