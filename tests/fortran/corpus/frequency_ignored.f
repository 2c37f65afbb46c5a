C     FREQUENCY IGNORED: one feature, prints  name => value
      FREQUENCY 20(1,2)
      I = 3
   20 TYPE 10, I
   10 FORMAT($FREQ => $I5)
      STOP
      END
