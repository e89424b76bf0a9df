! A fretting-fatigue code's use of the load cycle: the paper's case
! (gamma = 0, Q-bar = 0.31e-5, mu = 0.5, nu = 0.3) advanced in N; at every
! report N the SWT parameter over the whole load cycle (2 x 21 instants) on
! a 40 x 20 grid below the contact, where its maximum sits and its value,
! and the same averaged over a critical distance L = 0.05 a(0) straight down
! from that hot spot (Taylor's point and line methods). Dimensionless units
! (lengths in R, printed as fractions of a(0); stresses in sigma-bar =
! 2 sigma/(pi E*), strains true strains; SWT in sigma-bar: SWT/(pi E*/2)).
! From N of about 1e5 on the hot spot sits at the stick-slip boundary
! x = +-c* at the surface, where the stresses are singular and the mesh does
! not resolve them: SWT_max there changes with the mesh (more nodes) and is
! no limit; the point and line averages (SWT_point, SWT_line) are the
! numbers to read there. The row says so.
program swt_map
  use, intrinsic :: iso_c_binding, only: c_double
  use fretwear
  implicit none
  integer, parameter :: nx = 40, nz = 20, np = nx * nz
  real(c_double) :: x(np), z(np), par(6, np), cd(6, 1)
  real(c_double) :: reports(4) = [0.0d0, 1.0d3, 1.0d4, 1.0d6]
  real(c_double) :: a0, L, cstar
  character(len=8) :: where
  type(fw_params_t) :: prm
  type(fw_case_t) :: cs
  type(fw_fatigue_constants) :: k
  integer :: i, j, r, imax

  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.310d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_D_BAR, 0.002d0)
  call prm%set(FW_GAMMA, 0.0d0)
  call prm%set(FW_MU, 0.5d0)
  call prm%set(FW_NODES, 200.0d0)
  call prm%set(FW_SCHEME, real(FW_SCHEME_BDF2, c_double))
  call cs%create(prm)
  a0 = cs%scalar(FW_SCALAR_A0)
  cstar = cs%scalar(FW_SCALAR_C_STAR)
  L = 0.05d0 * a0
  do i = 1, nx
    do j = 1, nz
      x((i - 1) * nz + j) = a0 * (-1.5d0 + 3.0d0 * (i - 1) / (nx - 1))
      z((i - 1) * nz + j) = a0 * 0.5d0 * (j - 1) / (nz - 1)
    end do
  end do
  k%criteria = FW_FATIGUE_SWT
  k%nu = 0.3d0
  write (*, '(a, f7.4, a)') 'x, z as fractions of a(0); SWT in pi E*/2; c* = ', &
    cstar / a0, ' a(0)'
  write (*, '(a)') '         N   x_max/a0   z_max/a0    SWT_max  plane_deg' // &
    '   SWT_point    SWT_line  where'
  do r = 1, size(reports)
    if (reports(r) > 0) call cs%advance(reports(r))
    call cs%fatigue(k, x, z, par)
    imax = maxloc(par(1, :), 1)
    call cs%critical_distance(k, L, 90.0d0, x(imax:imax), z(imax:imax), cd)
    ! the grid point nearest +-c* at the surface: the unresolved band
    where = ''
    if (z(imax) == 0 .and. abs(abs(x(imax)) - cstar) < 1.5d0 * a0 / (nx - 1)) &
      where = '  at c*'
    write (*, '(f10.0, 2f11.4, es11.3, f11.2, 2es12.3, a)') reports(r), &
      x(imax) / a0, z(imax) / a0, par(1, imax), par(2, imax), cd(1, 1), &
      cd(4, 1), trim(where)
  end do
  write (*, '(a)') 'at c*: at the stick-slip boundary, where the stresses are singular:', &
    '  SWT_max there is mesh-limited (it changes with the number of nodes), no limit;', &
    '  read SWT_point and SWT_line'
  call cs%destroy()
  call prm%destroy()
end program swt_map
