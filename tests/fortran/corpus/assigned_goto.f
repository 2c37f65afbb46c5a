C     ASSIGNED GOTO: one feature, prints  name => value
      ASSIGN 30 TO K
      GO TO K, (20,30)
   20 J = 20
      GO TO 50
   30 J = 30
   50 TYPE 10, J
   10 FORMAT($AGOTO => $I5)
      STOP
      END
