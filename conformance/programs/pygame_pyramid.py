# pyfixedgl-compare: frames=3 keys=2:w
"""pygame tutorial style: a smooth-coloured pyramid and a flat-lit quad floor drawn with
glBegin/glEnd every frame, rotation per frame, 'w' toggles glPolygonMode GL_LINE;
pygame.time.Clock().tick(30) and get_ticks()."""
import sys
import pygame
from pygame.locals import *
from OpenGL.GL import *
from OpenGL.GLU import *


def pyramid():
    glBegin(GL_TRIANGLES)
    for (a, b) in (((1, 0, 1), (1, 0, -1)), ((1, 0, -1), (-1, 0, -1)),
                   ((-1, 0, -1), (-1, 0, 1)), ((-1, 0, 1), (1, 0, 1))):
        glColor3f(1.0, 0.0, 0.0)
        glVertex3f(0.0, 1.5, 0.0)
        glColor3f(0.0, 1.0, 0.0)
        glVertex3fv(a)
        glColor3f(0.0, 0.0, 1.0)
        glVertex3fv(b)
    glEnd()


def floor():
    glColor3f(0.4, 0.4, 0.4)
    glBegin(GL_QUADS)
    glVertex3f(-3, -0.01, -3)
    glVertex3f(-3, -0.01, 3)
    glVertex3f(3, -0.01, 3)
    glVertex3f(3, -0.01, -3)
    glEnd()


pygame.init()
screen = pygame.display.set_mode((200, 200), DOUBLEBUF | OPENGL | HWSURFACE)
glViewport(0, 0, 200, 200)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(60.0, 1.0, 0.5, 20.0)
glMatrixMode(GL_MODELVIEW)
glEnable(GL_DEPTH_TEST)
glShadeModel(GL_SMOOTH)
clock = pygame.time.Clock()
wire = False
while True:
    for event in pygame.event.get():
        if event.type == QUIT:
            pygame.quit()
            sys.exit()
        if event.type == KEYDOWN and event.key == K_w:
            wire = not wire
    ticks = pygame.time.get_ticks()
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE if wire else GL_FILL)
    glClearColor(0.05, 0.05, 0.05, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 2.5, 5, 0, 0.3, 0, 0, 1, 0)
    glRotatef(ticks * 0.5, 0, 1, 0)
    floor()
    pyramid()
    pygame.display.flip()
    clock.tick(30)
