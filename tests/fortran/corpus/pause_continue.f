C     PAUSE CONTINUE: one feature, prints  name => value
      I = 4
      PAUSE 7
      TYPE 10, I
   10 FORMAT($PAUSE => $I5)
      STOP
      END
