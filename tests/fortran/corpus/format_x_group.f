C     FORMAT X GROUP: one feature, prints  name => value
      X = 1.5
      Y = 2.5
      TYPE 10, X, Y
   10 FORMAT($GROUP =>$2(1X,F6.2))
      STOP
      END
